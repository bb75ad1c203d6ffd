#pragma once
// Exact-to-a-raster one-target sensing distances: the admissible heuristic of the `optimal`
// search (and of lrta with heuristic=table).
//
// The fewest tree steps a vehicle needs to sense one target depends only on the target's
// position q in the vehicle's body frame and on the look-back state s = (last move, move before)
// of the pruned tree (§3.5.2): call it V_s(q). It obeys
//     V_s(q) = 0                      if q is inside the footprint,
//     V_s(q) = 1 + min_m V_{s'}(q')   over the moves m allowed in s, s' = (m, last(s)),
//                                     q' = R(-dpsi_m) (q - c_m) (the target in the child frame)
// (with sensing along steps, V = 1 also wherever step m sweeps the footprint over q).
// SensingTable tabulates a lower bound of V on a body-frame raster of square cells by a reverse
// breadth-first "push": level 0 = the cells that touch the footprint; a cell gets level k when,
// for some allowed move, its preimage under the child transform -- the cell's image square,
// bounded by the disc of the cell's circumradius about the image of its centre -- touches a
// cell of level k-1. Admissibility (table <= V for every point of a cell): by induction on V,
// if q has V_s(q) = k through child point q' with V_{s'}(q') = k-1, the cell holding q' has
// level <= k-1, and pushing that cell marks every cell its image square can touch, including
// the one holding q, with level <= k. Over-marking only lowers levels, so rounding errors can
// only make the bound weaker, never inadmissible. The induction needs q' to stay inside the
// raster; a path that leaves the raster square [-E, E]^2 and comes back to sense the target flies
// at least (E - |q|) + (E - reach) (reach = farthest footprint point), so the bound used is
// min(level, ceil((2E - |q| - reach) / dS)), and outside the raster ceil((|q| - reach) / dS)
// (each step moves the vehicle at most dS). Built once per configuration (step, turn radius,
// footprint, sensing rule, tree shape, raster) and cached in memory for the process.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sensepath/discrete/tree.h"

namespace sensepath::discrete {

class SensingTable {
 public:
  /// Lengths in turn radii (the tree's search frame, tree.h), so one table serves a
  /// configuration at every scale.
  static constexpr double kDefaultExtent = 4.0;
  struct Config {
    double step_rad = 0.235;
    bool pruned = true;
    SensingRule rule = SensingRule::kNodes;
    double cell = 0.01;   ///< raster cell side (17 ft at R_t = 1700 ft)
    double extent = kDefaultExtent;  ///< raster covers [-extent, extent]^2 of the body frame
  };
  /// The largest raster side in cells (4 look-back states of 4096^2 one-byte cells: 64 MB).
  static constexpr int kMaxCellsPerSide = 4096;

  /// Builds the table (about 1 s for the default raster), or maps it read-only from `file`
  /// when that holds a table saved under the same `key` (pages are read on demand and shared by
  /// every process that maps the file); a built table is saved there (if `file` is set).
  SensingTable(const Config& config, const Footprint& sensor, const std::string& file = "",
               const std::string& key = "");

  /// The cached table for `model`'s configuration (built on first use; thread-safe). Tables
  /// are also kept on disk between processes in $SENSEPATH_CACHE_DIR (else
  /// $XDG_CACHE_HOME/sensepath, else ~/.cache/sensepath; SENSEPATH_CACHE_DIR=off: memory only),
  /// under a key that holds the configuration and kCodeVersion.
  static std::shared_ptr<const SensingTable> For(const TreeModel& model, double cell,
                                                 double extent = kDefaultExtent);
  /// The version of the table's construction and file layout, part of every cache key and
  /// file: bump it whenever either changes, so that no process reads a table older code built.
  static constexpr int kCodeVersion = 2;

  /// Code of the look-back state (last, before) for Steps(); kNone counts as straight. With a
  /// footprint symmetric about the body x axis the table stores only the states whose last turn
  /// is left or none (SS, LS, SL, LL); a right-turn state is its mirror image (y -> -y).
  int StateIndex(Move last, Move before) const {
    if (!config_.pruned) return 0;
    auto k = [](Move m) { return m == Move::kNone ? 2 : static_cast<int>(m); };
    return state_code_[k(last) * 3 + k(before)];
  }

  /// Lower bound on the steps to sense the body-frame point (bx, by) from state `state`.
  int Steps(int state, double bx, double by) const {
    if (state & 1) by = -by;
    const double fx = (bx + config_.extent) * inv_cell_, fy = (by + config_.extent) * inv_cell_;
    const double r = std::sqrt(bx * bx + by * by);
    if (fx < 0 || fy < 0 || fx >= n_ || fy >= n_) return EuclidSteps(r);
    const int level = levels_[static_cast<size_t>(state >> 1) * n_ * n_ +
                              static_cast<size_t>(fy) * n_ + static_cast<size_t>(fx)];
    const double exit = 2.0 * config_.extent - r - reach_;
    const int exit_steps = exit <= 0 ? 0 : static_cast<int>(std::ceil(exit / ds_ - 1e-9));
    return std::min(level, exit_steps);
  }

  /// The table bound of a node of `model`'s tree: Steps() of each unsensed target i into
  /// steps[i] (sensed targets' entries untouched), returning their max (0 when all are sensed).
  /// The one-target term of optimal's heuristic and lrta's heuristic=table.
  int TargetSteps(const TreeModel& model, const NodeState& node, int* steps) const {
    const int state = StateIndex(node.last, node.before);
    const auto& targets = model.scenario().targets;
    int most = 0;
    for (int i = 0; i < model.target_count(); ++i) {
      if (node.sensed & (TargetMask{1} << i)) continue;
      const Eigen::Vector2d q = node.frame.ToBody(targets[i]);
      steps[i] = Steps(state, q.x(), q.y());
      most = std::max(most, steps[i]);
    }
    return most;
  }

  /// ceil((r - reach) / dS), the Euclidean bound.
  int EuclidSteps(double r) const {
    const double d = r - reach_;
    return d <= 0 ? 0 : static_cast<int>(std::ceil(d / ds_ - 1e-9));
  }

  const Config& config() const { return config_; }
  double build_seconds() const { return build_s_; }
  bool loaded_from_disk() const { return loaded_; }
  size_t bytes() const { return bytes_; }
  int max_level() const { return max_level_; }

 private:
  Config config_;
  int n_ = 0;
  double inv_cell_ = 0, ds_ = 0, reach_ = 0;
  const uint8_t* levels_ = nullptr;  ///< 255 = not reached within the raster
  size_t bytes_ = 0;
  std::vector<uint8_t> built_;           ///< the levels, when built by this process
  std::shared_ptr<const void> mapping_;  ///< the cache file mapped read-only, when loaded
  int state_code_[9] = {};       ///< (last * 3 + before) -> stored state * 2 + mirrored
  int max_level_ = 0;
  double build_s_ = 0;
  bool loaded_ = false;

  bool Load(const std::string& path, const std::string& key);
  void Save(const std::string& path, const std::string& key) const;
};

}  // namespace sensepath::discrete
