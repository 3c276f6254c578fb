#pragma once
/// \file
/// The reachable workspace of an arm within its joint limits, and where in it the arm can be
/// near-singular (sigma_min(J_e) below a threshold, Sec. 2.2.1.1), as two rasters over the
/// square around the reach disc. Qt-free and deterministic, so the app
/// can compute them on a worker thread and cancel a computation an arm edit made stale.
///
/// How: joint 1 turns the whole chain, so the chain from joint 2 on is marked in joint 1's
/// frame and then swept over joint 1's range in polar bins. The last two joints are swept
/// continuously (steps of half a fine cell at the tip); the joints between joint 1 and them
/// are sampled at their limits, at 0 and pi (where a planar chain's workspace boundary lies
/// when no limit binds) and at Halton points. Up to three joints the map is therefore exact up
/// to the raster; from four on, cells near the boundary that only rare postures reach can be
/// missed.

#include <atomic>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"

namespace redlab {

struct WorkspaceMapOptions {
  int cells{256};  ///< Cells per side of the square grid over the reach disc (8 ... 4096).
  /// A cell is marked singular where a posture reaching it has sigma_min(J_e) below this
  /// (m, or m/rad: J_e of the position task).
  double singularityThreshold{0.05};
  /// Halton postures of the joints between joint 1 and the last two (arms of four or more).
  int samples{64};
  /// The travel (m) taken for a side of a prismatic joint that has no limit there.
  double unlimitedSlide{1.0};
};

/// Two rasters, row-major from the lower-left corner: cell (column i, row j) covers
/// [origin.x + i h, origin.x + (i + 1) h) x [origin.y + j h, origin.y + (j + 1) h).
struct WorkspaceMap {
  Eigen::Vector2d origin{Eigen::Vector2d::Zero()};
  double cellSize{0.0};                   ///< h (m)
  int cells{0};                           ///< Columns = rows.
  double reach{0.0};                      ///< Radius of the disc the grid covers (m).
  std::vector<std::uint8_t> reachable{};  ///< 1: some posture within the limits reaches it.
  std::vector<std::uint8_t> singular{};   ///< 1: some such posture has sigma_min < threshold.
  bool complete{false};  ///< False when the computation was cancelled; the rasters are empty.

  int index(int column, int row) const { return row * cells + column; }
  Eigen::Vector2d cellCentre(int column, int row) const {
    return origin + cellSize * Eigen::Vector2d(column + 0.5, row + 0.5);
  }
  /// The cell containing p, or -1 outside the grid.
  int cellAt(const Eigen::Vector2d& p) const;
  /// Area of the reachable cells (m^2).
  double reachableArea() const;
};

/// Computes both rasters for `arm` (validateArmModel() must accept it; std::invalid_argument
/// otherwise, and for options out of range). `cancel`, when given, is polled often; once it
/// reads true the computation stops and returns a map with complete = false.
WorkspaceMap computeWorkspaceMap(const ArmModel& arm, const WorkspaceMapOptions& options = {},
                                 const std::atomic<bool>* cancel = nullptr);

}  // namespace redlab
