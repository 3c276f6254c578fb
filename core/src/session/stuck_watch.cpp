#include "redlab/session/stuck_watch.h"

#include <algorithm>
#include <limits>
#include <utility>

#include "session_detail.h"

namespace redlab {
namespace {

// Past this many names or groups a 32-link arm among 14 obstacles fills the status line with
// pairs; the rest is counted instead.
constexpr std::size_t kNamedAtMost = 3;

std::string obstacleNames(const std::vector<int>& obstacles) {
  const auto name = [](int obstacle) { return "O" + std::to_string(obstacle + 1); };
  std::string text;
  if (obstacles.size() > kNamedAtMost) {
    text = std::to_string(obstacles.size()) + " obstacles: ";
    for (std::size_t i = 0; i < kNamedAtMost; ++i)
      text += name(obstacles[i]) + ", ";
    return text + "\u2026";
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    text += (i == 0 ? "" : i + 1 == obstacles.size() ? " and " : ", ") + name(obstacles[i]);
  return text;
}

}  // namespace

std::string describeObstacleHolds(std::vector<ObstacleHold> holds) {
  std::sort(holds.begin(), holds.end(), [](const ObstacleHold& a, const ObstacleHold& b) {
    return a.link != b.link ? a.link < b.link : a.obstacle < b.obstacle;
  });
  // Each link with the obstacles that hold it, in link order.
  std::vector<std::pair<int, std::vector<int>>> links;
  for (const ObstacleHold& hold : holds) {
    if (links.empty() || links.back().first != hold.link)
      links.push_back({hold.link, {}});
    std::vector<int>& obstacles = links.back().second;
    if (obstacles.empty() || obstacles.back() != hold.obstacle)
      obstacles.push_back(hold.obstacle);
  }
  // Neighbouring links held by the same obstacles form one group.
  struct Group {
    int first{0};
    int last{0};
    std::vector<int> obstacles;
  };
  std::vector<Group> groups;
  for (const auto& [link, obstacles] : links) {
    if (!groups.empty() && groups.back().last + 1 == link && groups.back().obstacles == obstacles)
      groups.back().last = link;
    else
      groups.push_back({link, link, obstacles});
  }
  std::string text;
  for (std::size_t g = 0; g < groups.size() && g < kNamedAtMost; ++g) {
    const Group& group = groups[g];
    const std::string range = group.first == group.last
                                  ? "link " + std::to_string(group.first + 1)
                                  : "links " + std::to_string(group.first + 1) + "\u2013" +
                                        std::to_string(group.last + 1);
    text += (g == 0 ? "" : "; ") + range + " held by " + obstacleNames(group.obstacles);
  }
  if (groups.size() > kNamedAtMost) {
    int more = 0;
    for (std::size_t g = kNamedAtMost; g < groups.size(); ++g)
      more += groups[g].last - groups[g].first + 1;
    text += "; " + std::to_string(more) + " more link" + (more == 1 ? "" : "s") + " held";
  }
  return text;
}

bool StuckWatch::update(const LiveStepResult& step, double liveTime) {
  using session_detail::kStuckDistance;
  const bool watching = step.ok() && step.x.size() >= 2 && step.error.size() >= 2;
  // The step's x and error are those before it: a frame late, which a one-second watch
  // does not notice, and nothing to compute.
  if (!watching || step.error.head<2>().norm() < kStuckDistance || since_ < 0.0 ||
      (step.x.head<2>() - anchor_).norm() >= kStuckDistance) {
    if (watching)
      anchor_ = step.x.head<2>();
    since_ = watching ? liveTime : -1.0;
    stuck_ = false;
    return false;
  }
  if (!stuck_ && liveTime - since_ >= session_detail::kStuckSeconds) {
    stuck_ = true;
    reported_ = -std::numeric_limits<double>::infinity();
  }
  return stuck_;
}

bool StuckWatch::reportDue(double liveTime) {
  // The distance changes slowly: once a second is enough, not every frame.
  if (liveTime - reported_ < session_detail::kStuckSeconds)
    return false;
  reported_ = liveTime;
  return true;
}

void StuckWatch::restart() {
  since_ = -1.0;
  stuck_ = false;
}

}  // namespace redlab
