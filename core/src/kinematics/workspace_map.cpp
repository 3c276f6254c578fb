#include "redlab/kinematics/workspace_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "redlab/math_constants.h"

namespace redlab {

namespace {

constexpr int kMinCells = 8;
constexpr int kMaxCells = 4096;
constexpr int kMaxSamples = 1 << 20;
// Beyond this many combinations of special values the outer joints get Halton points only.
constexpr std::size_t kMaxSpecialPostures = 4096;

// [lower, upper] of one joint as the map sweeps it.
struct JointRange {
  double lower{0.0};
  double upper{0.0};
};

JointRange rangeOf(const Joint& joint, double unlimitedSlide) {
  const bool revolute = joint.type == JointType::Revolute;
  const double open = revolute ? kPi : unlimitedSlide;
  JointRange range{-open, open};
  if (joint.limits) {
    if (std::isfinite(joint.limits->lower))
      range.lower = joint.limits->lower;
    if (std::isfinite(joint.limits->upper))
      range.upper = joint.limits->upper;
  }
  // A revolute range of a full turn or more reaches every angle once.
  if (revolute && range.upper - range.lower >= 2.0 * kPi)
    range = {-kPi, kPi};
  return range;
}

// The farthest the joint's link can put the next joint from this one.
double linkReach(const Joint& joint, const JointRange& range) {
  if (joint.type == JointType::Revolute)
    return joint.length;
  return std::max(std::abs(joint.length + range.lower), std::abs(joint.length + range.upper));
}

// The chain walked from the base: the current position and heading, and the sums from which
// J_e J_e^T follows for any tip t in O(1). A revolute joint at p contributes the column
// perp(t - p), so |t - p|^2 I - (t - p)(t - p)^T to J J^T; a prismatic joint along u the
// column u, so u u^T.
struct ChainState {
  Eigen::Vector2d position{Eigen::Vector2d::Zero()};
  double heading{0.0};
  int revolute{0};
  Eigen::Vector2d sum{Eigen::Vector2d::Zero()};  ///< sum of revolute p
  double squares{0.0};                           ///< sum of |p|^2
  double xx{0.0}, xy{0.0}, yy{0.0};              ///< sum of p p^T
  double uxx{0.0}, uxy{0.0}, uyy{0.0};           ///< sum of prismatic u u^T
};

// The state after `joint` at value q (the joint's own contribution to J included).
ChainState chainAfter(const ChainState& in, const Joint& joint, double q) {
  ChainState out = in;
  if (joint.type == JointType::Revolute) {
    const Eigen::Vector2d& p = in.position;
    ++out.revolute;
    out.sum += p;
    out.squares += p.squaredNorm();
    out.xx += p.x() * p.x();
    out.xy += p.x() * p.y();
    out.yy += p.y() * p.y();
    out.heading += q;
    out.position += joint.length * Eigen::Vector2d(std::cos(out.heading), std::sin(out.heading));
  } else {
    const Eigen::Vector2d u(std::cos(in.heading), std::sin(in.heading));
    out.uxx += u.x() * u.x();
    out.uxy += u.x() * u.y();
    out.uyy += u.y() * u.y();
    out.position += (joint.length + q) * u;
  }
  return out;
}

// Whether sigma_min(J_e) < threshold at tip t, for a chain of `dof` joints summed in `s`.
bool nearSingular(const ChainState& s, double tx, double ty, double threshold, int dof) {
  const double r = s.revolute;
  const double trace =
      r * (tx * tx + ty * ty) - 2.0 * (tx * s.sum.x() + ty * s.sum.y()) + s.squares;
  const double a11 = trace - (r * tx * tx - 2.0 * tx * s.sum.x() + s.xx) + s.uxx;
  const double a22 = trace - (r * ty * ty - 2.0 * ty * s.sum.y() + s.yy) + s.uyy;
  const double a12 = -(r * tx * ty - tx * s.sum.y() - ty * s.sum.x() + s.xy) + s.uxy;
  const double mean = 0.5 * (a11 + a22);
  const double spread = 0.25 * (a11 - a22) * (a11 - a22) + a12 * a12;
  const double t2 = threshold * threshold;
  if (dof < 2)  // one joint: its only singular value is sqrt(lambda_max)
    return mean + std::sqrt(spread) < t2;
  // lambda_min = mean - sqrt(spread) < t2, without the square root.
  const double gap = mean - t2;
  return gap < 0.0 || gap * gap < spread;
}

// The i-th (1-based) Halton number in the given prime base.
double halton(int index, int base) {
  double result = 0.0;
  double fraction = 1.0 / base;
  for (int i = index; i > 0; i /= base) {
    result += fraction * (i % base);
    fraction /= base;
  }
  return result;
}

int prime(int k) {
  static const int primes[] = {2,  3,  5,  7,   11,  13,  17,  19,  23,  29, 31,
                               37, 41, 43, 47,  53,  59,  61,  67,  71,  73, 79,
                               83, 89, 97, 101, 103, 107, 109, 113, 127, 131};
  return primes[k % 32];
}

// Values of the outer joints to try: every combination of each joint's limits and of 0 and
// pi where inside its range (the boundary of a planar chain's workspace is reached with
// links aligned or at limits), then Halton points.
std::vector<std::vector<double>> outerPostures(const std::vector<const Joint*>& joints,
                                               const std::vector<JointRange>& ranges, int samples) {
  std::vector<std::vector<double>> special(joints.size());
  std::size_t combinations = 1;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointRange& r = ranges[j];
    std::vector<double>& values = special[j];
    const bool revolute = joints[j]->type == JointType::Revolute;
    if (revolute && r.upper - r.lower >= 2.0 * kPi) {
      values = {0.0, kPi};  // a full turn: -pi is pi
    } else {
      values = {r.lower, r.upper};
      const std::vector<double> aligned =
          revolute ? std::vector<double>{0.0, kPi, -kPi} : std::vector<double>{0.0};
      for (double v : aligned)
        if (v > r.lower && v < r.upper)
          values.push_back(v);
    }
    combinations *= values.size();
  }
  std::vector<std::vector<double>> postures;
  if (joints.empty()) {
    postures.emplace_back();
    return postures;
  }
  if (combinations <= kMaxSpecialPostures) {
    std::vector<std::size_t> digit(joints.size(), 0);
    for (std::size_t c = 0; c < combinations; ++c) {
      std::vector<double> posture(joints.size());
      for (std::size_t j = 0; j < joints.size(); ++j)
        posture[j] = special[j][digit[j]];
      postures.push_back(std::move(posture));
      for (std::size_t j = 0; j < joints.size(); ++j) {
        if (++digit[j] < special[j].size())
          break;
        digit[j] = 0;
      }
    }
  }
  for (int i = 1; i <= samples; ++i) {
    std::vector<double> posture(joints.size());
    for (std::size_t j = 0; j < joints.size(); ++j)
      posture[j] = ranges[j].lower +
                   (ranges[j].upper - ranges[j].lower) * halton(i, prime(static_cast<int>(j)));
    postures.push_back(std::move(posture));
  }
  return postures;
}

// Values from lower to upper (both included) such that consecutive ones move a point at
// distance `lever` by at most `step`.
int stepCount(const JointRange& range, double lever, double step) {
  const double span = range.upper - range.lower;
  if (span <= 0.0 || lever <= 0.0)
    return 1;
  return static_cast<int>(std::ceil(span * lever / step)) + 1;
}

bool stopRequested(const std::atomic<bool>* cancel) {
  return cancel && cancel->load(std::memory_order_relaxed);
}

// atan2 to about 1e-5 rad, a few times faster than std::atan2: it only picks a bin of
// 2 pi / (4 cells) rad for each of millions of points.
double binAngle(double y, double x) {
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double high = std::max(ax, ay);
  if (high == 0.0)
    return 0.0;
  const double a = std::min(ax, ay) / high;
  const double s = a * a;
  double r = ((-0.0464964749 * s + 0.15931422) * s - 0.327622764) * s * a + a;
  if (ay > ax)
    r = 0.5 * kPi - r;
  if (x < 0.0)
    r = kPi - r;
  return y < 0.0 ? -r : r;
}

// Where the marked tips go. When joint 1 turns the chain, into polar bins around it (ring r
// covers radii [r d_r, (r + 1) d_r), bin b the angles [-pi + b d_b, -pi + (b + 1) d_b)), so
// that its sweep is a shift in angle; else straight into the output cells.
struct Marks {
  bool polar{false};
  int columns{0};  ///< Bins per ring, or cells per row.
  int rows{0};     ///< Rings, or rows of cells.
  double reach{0.0};
  double radial{0.0};   ///< Ring width, or cell size.
  double angular{0.0};  ///< Bin width (rad).
  std::vector<std::uint8_t> reachable{};
  std::vector<std::uint8_t> singular{};

  // Rings as wide as an output cell: a cell centre then reads the ring of its own radius.
  Marks(bool inPolar, int cells, double r) : polar(inPolar), reach(r) {
    columns = polar ? 4 * cells : cells;
    rows = polar ? (cells + 1) / 2 : cells;
    radial = 2.0 * r / cells;
    angular = 2.0 * kPi / columns;
    reachable.assign(static_cast<std::size_t>(columns) * rows, 0);
    singular.assign(reachable.size(), 0);
  }
  // The slot of point (x, y), or -1 outside.
  int slot(double x, double y) const {
    int row, column;
    if (polar) {
      row = static_cast<int>(std::sqrt(x * x + y * y) / radial);
      column = static_cast<int>((binAngle(y, x) + kPi) / angular);
      column = std::min(column, columns - 1);
    } else {
      column = static_cast<int>(std::floor((x + reach) / radial));
      row = static_cast<int>(std::floor((y + reach) / radial));
      if (column < 0)
        return -1;
    }
    if (row < 0 || row >= rows)
      return -1;
    return row * columns + column;
  }
};

// A circular bitmap per ring, after joint 1's sweep: bin b of a ring covers the angles
// [-pi + b d, -pi + (b + 1) d).
void sweepRing(const std::uint8_t* in, std::uint8_t* out, int bins, int fromBin, int toBin) {
  const int width = toBin - fromBin + 1;
  if (std::none_of(in, in + bins, [](std::uint8_t v) { return v != 0; }))
    return;
  if (width >= bins) {
    std::fill(out, out + bins, 1);
    return;
  }
  // out[b] = any in[b - k] for k = fromBin ... toBin (indices mod bins): a window count.
  const auto at = [&](int b) { return in[((b % bins) + bins) % bins]; };
  int count = 0;
  for (int k = fromBin; k <= toBin; ++k)
    count += at(-k);
  for (int b = 0; b < bins; ++b) {
    out[b] = count > 0 ? 1 : 0;
    count += at(b + 1 - fromBin) - at(b - toBin);
  }
}

}  // namespace

int WorkspaceMap::cellAt(const Eigen::Vector2d& p) const {
  if (cells <= 0 || cellSize <= 0.0)
    return -1;
  const int i = static_cast<int>(std::floor((p.x() - origin.x()) / cellSize));
  const int j = static_cast<int>(std::floor((p.y() - origin.y()) / cellSize));
  if (i < 0 || j < 0 || i >= cells || j >= cells)
    return -1;
  return index(i, j);
}

double WorkspaceMap::reachableArea() const {
  const auto count = std::count(reachable.begin(), reachable.end(), std::uint8_t{1});
  return static_cast<double>(count) * cellSize * cellSize;
}

WorkspaceMap computeWorkspaceMap(const ArmModel& arm, const WorkspaceMapOptions& options,
                                 const std::atomic<bool>* cancel) {
  const std::string problem = validateArmModel(arm);
  if (!problem.empty())
    throw std::invalid_argument(problem);
  if (options.cells < kMinCells || options.cells > kMaxCells)
    throw std::invalid_argument("workspace map: cells must be from " + std::to_string(kMinCells) +
                                " to " + std::to_string(kMaxCells));
  if (!(options.singularityThreshold >= 0.0) || !std::isfinite(options.singularityThreshold))
    throw std::invalid_argument("workspace map: the singularity threshold must be a number >= 0");
  if (options.samples < 0 || options.samples > kMaxSamples)
    throw std::invalid_argument("workspace map: samples must be from 0 to " +
                                std::to_string(kMaxSamples));
  if (!(options.unlimitedSlide > 0.0) || !std::isfinite(options.unlimitedSlide))
    throw std::invalid_argument("workspace map: the unlimited slide must be a number > 0");

  const int n = arm.dof();
  std::vector<JointRange> ranges;
  double reach = 0.0;
  for (const Joint& joint : arm.joints) {
    ranges.push_back(rangeOf(joint, options.unlimitedSlide));
    reach += linkReach(joint, ranges.back());
  }
  // A grid a little larger than the reach, so a tip at full stretch falls inside it.
  reach = std::max(reach, 1e-6) * (1.0 + 1e-9);

  WorkspaceMap map;
  map.cells = options.cells;
  map.reach = reach;
  map.cellSize = 2.0 * reach / options.cells;
  map.origin = Eigen::Vector2d(-reach, -reach);

  // Joint 1 turns everything after it: mark the rest in its frame, sweep it afterwards.
  const bool rotating = arm.joints.front().type == JointType::Revolute;
  ChainState base;
  std::size_t first = 0;
  if (rotating) {
    base = chainAfter(base, arm.joints.front(), 0.0);
    first = 1;
  }
  std::vector<const Joint*> chain;
  std::vector<JointRange> chainRanges;
  for (std::size_t j = first; j < arm.joints.size(); ++j) {
    chain.push_back(&arm.joints[j]);
    chainRanges.push_back(ranges[j]);
  }
  const std::size_t tail = std::min<std::size_t>(chain.size(), 2);
  const std::size_t outerCount = chain.size() - tail;
  const std::vector<const Joint*> outer(chain.begin(), chain.begin() + outerCount);
  const std::vector<JointRange> outerRanges(chainRanges.begin(), chainRanges.begin() + outerCount);

  Marks marks(rotating, options.cells, reach);
  // The largest tip move between marked points: half a ring or cell, so none is skipped.
  const double step = 0.5 * marks.radial;
  const double threshold = options.singularityThreshold;
  const auto mark = [&](const ChainState& state, double x, double y) {
    const int c = marks.slot(x, y);
    if (c < 0)
      return;
    const auto k = static_cast<std::size_t>(c);
    marks.reachable[k] = 1;
    if (!marks.singular[k] && nearSingular(state, x, y, threshold, n))
      marks.singular[k] = 1;
  };

  // The last joint swept from `s`: an arc (R) or a segment (P), walked by a fixed rotation or
  // translation per step instead of a sine and cosine each.
  const auto sweepLast = [&](const ChainState& s, const Joint& joint, const JointRange& range) {
    const ChainState at = chainAfter(s, joint, range.lower);
    const int steps = joint.type == JointType::Revolute ? stepCount(range, joint.length, step)
                                                        : stepCount(range, 1.0, step);
    const double delta = steps > 1 ? (range.upper - range.lower) / (steps - 1) : 0.0;
    if (joint.type == JointType::Revolute) {
      const Eigen::Vector2d centre = s.position;
      double dx = at.position.x() - centre.x();
      double dy = at.position.y() - centre.y();
      const double c = std::cos(delta);
      const double sn = std::sin(delta);
      for (int i = 0; i < steps; ++i) {
        mark(at, centre.x() + dx, centre.y() + dy);
        const double rx = c * dx - sn * dy;
        dy = sn * dx + c * dy;
        dx = rx;
      }
    } else {
      const Eigen::Vector2d u(std::cos(s.heading), std::sin(s.heading));
      for (int i = 0; i < steps; ++i) {
        const Eigen::Vector2d tip = at.position + (i * delta) * u;
        mark(at, tip.x(), tip.y());
      }
    }
  };

  const std::vector<std::vector<double>> postures =
      outerPostures(outer, outerRanges, options.samples);
  for (const std::vector<double>& posture : postures) {
    if (stopRequested(cancel))
      return WorkspaceMap{};
    ChainState s = base;
    for (std::size_t j = 0; j < outer.size(); ++j)
      s = chainAfter(s, *outer[j], posture[j]);
    if (tail == 0) {
      mark(s, s.position.x(), s.position.y());
    } else if (tail == 1) {
      sweepLast(s, *chain.back(), chainRanges.back());
    } else {
      const Joint& middle = *chain[chain.size() - 2];
      const JointRange& middleRange = chainRanges[chain.size() - 2];
      const Joint& last = *chain.back();
      const double lever = middle.type == JointType::Revolute
                               ? middle.length + linkReach(last, chainRanges.back())
                               : 1.0;
      const int steps = stepCount(middleRange, lever, step);
      const double delta = steps > 1 ? (middleRange.upper - middleRange.lower) / (steps - 1) : 0.0;
      for (int i = 0; i < steps; ++i) {
        if ((i & 63) == 0 && stopRequested(cancel))
          return WorkspaceMap{};
        const ChainState m = chainAfter(s, middle, middleRange.lower + i * delta);
        sweepLast(m, last, chainRanges.back());
      }
    }
  }

  if (!rotating) {
    map.reachable = std::move(marks.reachable);
    map.singular = std::move(marks.singular);
    map.complete = true;
    return map;
  }
  if (stopRequested(cancel))
    return WorkspaceMap{};
  // Joint 1's sweep over its range, ring by ring, then the output cells read at their centres.
  const JointRange& turn = ranges.front();
  const int bins = marks.columns;
  const int fromBin = static_cast<int>(std::floor(turn.lower / marks.angular));
  const int toBin = static_cast<int>(std::ceil(turn.upper / marks.angular));
  std::vector<std::uint8_t> sweptReach(marks.reachable.size(), 0);
  std::vector<std::uint8_t> sweptSingular(marks.reachable.size(), 0);
  for (int r = 0; r < marks.rows; ++r) {
    const std::size_t row = static_cast<std::size_t>(r) * bins;
    sweepRing(&marks.reachable[row], &sweptReach[row], bins, fromBin, toBin);
    sweepRing(&marks.singular[row], &sweptSingular[row], bins, fromBin, toBin);
  }
  map.reachable.assign(static_cast<std::size_t>(map.cells) * map.cells, 0);
  map.singular.assign(map.reachable.size(), 0);
  for (int j = 0; j < map.cells; ++j) {
    if (stopRequested(cancel))
      return WorkspaceMap{};
    for (int i = 0; i < map.cells; ++i) {
      const Eigen::Vector2d p = map.cellCentre(i, j);
      const int c = marks.slot(p.x(), p.y());
      if (c < 0)
        continue;
      const auto k = static_cast<std::size_t>(map.index(i, j));
      map.reachable[k] = sweptReach[static_cast<std::size_t>(c)];
      map.singular[k] = sweptSingular[static_cast<std::size_t>(c)];
    }
  }
  map.complete = true;
  return map;
}

}  // namespace redlab
