#include "redlab/environment/environment.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace redlab {

double defaultBodyRadius(double influenceRadius) {
  return influenceRadius > 2.0 * kDefaultLinkThickness ? influenceRadius - kDefaultLinkThickness
                                                       : 0.5 * influenceRadius;
}

double Obstacle::effectiveBodyRadius() const {
  return bodyRadius ? *bodyRadius : defaultBodyRadius(radius);
}

bool Obstacle::guards(int link) const {
  return links.empty() || std::find(links.begin(), links.end(), link) != links.end();
}

bool Obstacle::operator==(const Obstacle& other) const {
  return centre == other.centre && radius == other.radius && velocity == other.velocity &&
         links == other.links && bodyRadius == other.bodyRadius;
}

void checkObstacles(const std::vector<Obstacle>& obstacles) {
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    if (!o.centre.allFinite() || !o.velocity.allFinite() || !std::isfinite(o.radius) ||
        o.radius <= 0.0)
      throw std::invalid_argument("obstacle " + std::to_string(i + 1) +
                                  ": centre, velocity and radius must be finite, radius > 0");
    if (o.bodyRadius &&
        !(std::isfinite(*o.bodyRadius) && *o.bodyRadius > 0.0 && *o.bodyRadius <= o.radius))
      throw std::invalid_argument("obstacle " + std::to_string(i + 1) +
                                  ": the body radius must be a finite number > 0 and at most "
                                  "the radius of the surface of influence");
  }
}

const std::vector<Obstacle>& Environment::none() {
  static const std::vector<Obstacle> empty;
  return empty;
}

}  // namespace redlab
