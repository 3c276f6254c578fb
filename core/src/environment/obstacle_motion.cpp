#include "redlab/environment/obstacle_motion.h"

#include <box2d/b2_body.h>
#include <box2d/b2_circle_shape.h>
#include <box2d/b2_edge_shape.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_world.h>

#include <cmath>
#include <stdexcept>

namespace redlab {

// The Box2D world: four static walls and one body per obstacle, rebuilt when the count changes.
struct ObstacleMotion::World {
  b2World world{b2Vec2(0.0f, 0.0f)};  // no gravity: the obstacles glide in the plane
  std::vector<b2Body*> bodies;
  std::vector<double> radii;
};

namespace {

b2Vec2 toB2(const Eigen::Vector2d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y())};
}

bool insideWalls(const Obstacle& o, const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) {
  return (o.centre.array() - o.radius >= lower.array()).all() &&
         (o.centre.array() + o.radius <= upper.array()).all();
}

}  // namespace

ObstacleMotion::ObstacleMotion(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper)
    : lower_(lower), upper_(upper), world_(std::make_unique<World>()) {
  if (!lower.allFinite() || !upper.allFinite() || (upper.array() <= lower.array()).any())
    throw std::invalid_argument("obstacle motion: the walls need lower < upper, finite");
  b2BodyDef wallsDef;
  b2Body* walls = world_->world.CreateBody(&wallsDef);
  const b2Vec2 corners[] = {toB2(lower),
                            {static_cast<float>(upper.x()), static_cast<float>(lower.y())},
                            toB2(upper),
                            {static_cast<float>(lower.x()), static_cast<float>(upper.y())}};
  for (int i = 0; i < 4; ++i) {
    b2EdgeShape edge;
    edge.SetTwoSided(corners[i], corners[(i + 1) % 4]);
    b2FixtureDef fixture;
    fixture.shape = &edge;
    fixture.restitution = 1.0f;
    // Box2D's default threshold (1 m/s) would stop a slow obstacle dead at the wall.
    fixture.restitutionThreshold = 0.0f;
    fixture.friction = 0.0f;
    walls->CreateFixture(&fixture);
  }
}

ObstacleMotion::~ObstacleMotion() = default;
ObstacleMotion::ObstacleMotion(ObstacleMotion&&) noexcept = default;
ObstacleMotion& ObstacleMotion::operator=(ObstacleMotion&&) noexcept = default;

void ObstacleMotion::step(std::vector<Obstacle>& obstacles, double dt) {
  if (!std::isfinite(dt) || dt <= 0.0)
    throw std::invalid_argument("obstacle motion: dt must be a number > 0");
  World& w = *world_;
  const bool rebuild = w.bodies.size() != obstacles.size() || [&] {
    for (std::size_t i = 0; i < obstacles.size(); ++i)
      if (w.radii[i] != obstacles[i].radius)
        return true;
    return false;
  }();
  if (rebuild) {
    for (b2Body* body : w.bodies)
      w.world.DestroyBody(body);
    w.bodies.clear();
    w.radii.clear();
    for (const Obstacle& obstacle : obstacles) {
      b2BodyDef def;
      def.type = b2_dynamicBody;
      def.bullet = true;  // fast throws must not tunnel through a wall
      def.linearDamping = 0.0f;
      b2Body* body = w.world.CreateBody(&def);
      b2CircleShape disc;
      disc.m_radius = static_cast<float>(obstacle.radius);
      b2FixtureDef fixture;
      fixture.shape = &disc;
      fixture.density = 1.0f;
      fixture.restitution = 1.0f;
      fixture.restitutionThreshold = 0.0f;
      fixture.friction = 0.0f;
      body->CreateFixture(&fixture);
      body->SetFixedRotation(true);
      w.bodies.push_back(body);
      w.radii.push_back(obstacle.radius);
    }
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    b2Body* body = w.bodies[i];
    const bool moving = o.velocity.squaredNorm() > 0.0 && insideWalls(o, lower_, upper_);
    // Obstacles at rest (or outside the walls) do not move: static bodies for this step.
    body->SetType(moving ? b2_dynamicBody : b2_staticBody);
    body->SetTransform(toB2(o.centre), 0.0f);
    body->SetLinearVelocity(moving ? toB2(o.velocity) : b2Vec2(0.0f, 0.0f));
    body->SetAwake(moving);
  }
  w.world.Step(static_cast<float>(dt), 8, 3);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    b2Body* body = w.bodies[i];
    if (body->GetType() != b2_dynamicBody)
      continue;
    const b2Vec2 p = body->GetPosition();
    const b2Vec2 v = body->GetLinearVelocity();
    obstacles[i].centre = Eigen::Vector2d(p.x, p.y);
    obstacles[i].velocity = Eigen::Vector2d(v.x, v.y);
  }
}

}  // namespace redlab
