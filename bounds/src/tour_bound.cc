#include "sensepath/bounds/tour_bound.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/planner.h"
#include "sensepath/core/sense.h"
#include "sensepath/dubins/dubins_path.h"

namespace sensepath::bounds {

void TourBoundOptions::Declare(OptionSet& set) {
  set.Add("arc_pieces", &arc_pieces, "pieces of a disk's circle in the first partition", 1, 4096);
  set.Add("edge_pieces", &edge_pieces, "pieces of each footprint edge in the first partition", 1,
          4096);
  set.Add("beta_pieces", &beta_pieces,
          "beta intervals (heading into a disk) per arc piece in the first partition", 1, 4096);
  set.Add("heading_pieces", &heading_pieces,
          "heading intervals per footprint piece in the first partition", 1, 4096);
  set.Add("gap_tolerance", &gap_tolerance, "stop once upper / lower - 1 is at most this", 0.0,
          1.0);
  set.Add("max_rounds", &max_rounds,
          "refinement rounds (splits of the relaxed optimum's cells) at most", 1, 100000000);
  set.Add("max_cells", &max_cells, "cells over all targets at most", 1, 100000);
  set.Add("max_states", &max_states, "states of one relaxed tour search at most", 1,
          int64_t{1} << 40);
  edge.Declare(set);
}

bool TourBoundOptions::IsValid(std::string* error) const { return edge.IsValid(error); }

double RelativeGap(double upper, double lower) {
  if (!std::isfinite(upper)) return std::nan("");
  if (lower > 0.0) return upper / lower - 1.0;
  return upper == 0.0 ? 0.0 : std::nan("");
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Sets up to which the relaxed tour is solved by dynamic programming in arrays (2^m x cells).
constexpr int kDpMaxSets = 16;
constexpr int64_t kDpMaxStates = int64_t{1} << 24;
// With a given start, the next shortest relaxed tours (by their last cell) whose loose edges are
// tightened beside the optimum's: each solve then finds fewer loose edges left (on the thesis
// scenarios 4 to 16 of them gave 10 to 20 % more rounds in a time limit than none; 64, fewer).
constexpr size_t kRunnersUp = 8;
// A free start's per-cell runs skip states this fraction above the best tour so far, so that
// each run leaves its cell a bound that later rounds can skip it by.
constexpr double kFirstMargin = 0.01;
// A disk cell's arc is split before its beta interval until the arc moves the cell's circle
// centres this many times less than beta does. Each edge's branch and bound splits beta
// itself, so a relaxed tour's edges are close to their cells' least lengths with beta wide;
// what is left is that the edges into and out of a cell may take different betas, which only
// splitting beta closes. Measured on two DTSPN instances (6 and 8 regions of radius 1, 20 s,
// 2 x 2 first cells), as a fraction of the reference lower bound: arcs weighted by their
// length alone, 1 gave 0.926 and 0.869, 10 gave 0.939 and 0.921, 30 gave 0.942 and 0.928;
// with the centres' reach as here, 1 gave 0.930 and 0.884; at 60 s 8 and 30 agree to 0.001.
constexpr double kArcFirst = 30.0;

// One target's sensing set: a disk of positions (any heading) or a footprint seen from the
// target.
struct SensingSet {
  int target = 0;
  Eigen::Vector2d t;
  double disk_radius = 0.0;  // > 0: a disk (region or disk sensor)
};

// A cell in the parameters of its boundary piece, with its geometry (CellGeometry).
struct Piece {
  int set = -1;     // -1: the start pose
  int edge = -1;    // footprint edge, -1 for a disk
  double u0 = 0.0, u1 = 0.0;  // disk: circle angles; footprint: parameter along the edge
  // Footprint: headings; disk: beta in [0, pi], the heading less the circle angle and pi/2
  // (ArcCell: into the disk or along it).
  double h0 = 0.0, h1 = 0.0;
  int parent = -1;
  bool alive = true;
  // A free start's first set: no relaxed tour starting at this cell is shorter (SolveByDp).
  double first_lb = 0.0;
  Cell cell;
};

class Relaxation {
 public:
  Relaxation(const Scenario& s, const TourBoundOptions& o, double memory_bytes)
      : scenario_(s), options_(o), memory_bytes_(memory_bytes) {
    rho_ = s.vehicle.turn_radius;
    for (size_t i = 0; i < s.targets.size(); ++i) {
      if (!s.free_start && SensedAt(s, i, s.start)) continue;  // the start senses it
      SensingSet set;
      set.target = static_cast<int>(i);
      set.t = s.targets[i];
      if (s.region(i) > 0.0)
        set.disk_radius = s.region(i);
      else if (s.sensor.is_disk())
        set.disk_radius = s.sensor.radius();
      sets_.push_back(set);
    }
    // Every angle of the partition is measured from a direction that turns with the scenario.
    double ref = s.start.heading;
    if (s.free_start) {
      ref = 0.0;
      if (s.targets.size() >= 2) {
        const Eigen::Vector2d d = s.targets[1] - s.targets[0];
        if (d.norm() > 0.0) ref = std::atan2(d.y(), d.x());
      }
    }
    // A closed tour with a free start that never leaves a set is not bounded by its entries.
    // It fits in the set's positions only if their reach is at least rho, and it meets every
    // other set, so their position disks must all meet (header).
    const auto reach = [&s](const SensingSet& set) {
      return set.disk_radius > 0.0 ? set.disk_radius : s.sensor.reach();
    };
    for (const SensingSet& set : sets_) {
      if (!s.free_start || reach(set) < rho_) continue;
      bool meets_all = true;
      for (const SensingSet& other : sets_)
        meets_all = meets_all && (other.t - set.t).norm() <= reach(set) + reach(other);
      if (meets_all) cap_ = kTwoPi * rho_;
    }
    if (!s.free_start) {
      Piece start;
      start.h0 = start.h1 = s.start.heading;
      start.cell = {s.start.position(), 0.0, s.start.heading, 0.0};
      start_ = AddPiece(start);
    }
    for (int k = 0; k < static_cast<int>(sets_.size()); ++k) InitialPieces(k, ref);
  }

  int sets() const { return static_cast<int>(sets_.size()); }
  int live_cells() const {
    int n = 0;
    for (const Piece& p : pieces_) n += p.alive && p.set >= 0;
    return n;
  }
  int total_pieces() const { return static_cast<int>(pieces_.size()); }
  double cap() const { return cap_; }
  /// The target whose sensing set holds a piece.
  int PieceTarget(int piece) const { return sets_[pieces_[piece].set].target; }

  // Computes the edges of every piece that has none yet.
  void ComputeEdges() {
    const int n = total_pieces();
    for (int i = 0; i < n; ++i) {
      weights_[i].resize(n, kInf);
      tight_[i].resize(n, 0);
    }
    for (int i = computed_; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        if (j < computed_ || j >= i) {
          SetEdge(i, j);
          if (j != i) SetEdge(j, i);
        }
      }
    computed_ = n;
  }

  // Bytes of the edge tables for `pieces` pieces (every piece ever made keeps its row).
  static double EdgeBytes(int pieces) {
    return static_cast<double>(pieces) * pieces * (sizeof(double) + sizeof(char));
  }
  // Whether `more` bytes beside the edge tables still fit in the memory limit.
  bool Fits(double more) const { return EdgeBytes(total_pieces()) + more <= memory_bytes_; }

  enum class SplitResult { kSplit, kMaxCells, kMemory };
  // Splits a piece in two along its widest parameter, appending the children to `children`;
  // refuses at the cap on cells or when the children's edges would not fit in memory.
  SplitResult Split(int index, std::vector<int>* children) {
    if (live_cells() + 1 > options_.max_cells) return SplitResult::kMaxCells;
    if (EdgeBytes(total_pieces() + 2) > memory_bytes_) return SplitResult::kMemory;
    const Piece parent = pieces_[index];
    const SensingSet& set = sets_[parent.set];
    // Split the parameter that widens the cell more: a beta interval w moves a disk cell's
    // circle centres by up to rho w / 2 and a heading interval w a footprint cell's by up to
    // |b -+ rho e_y| w / 2 (CellGeometry), a boundary piece by half its length.
    double heading_len = rho_ * (parent.h1 - parent.h0);
    if (set.disk_radius == 0.0) {
      const auto& v = scenario_.sensor.vertices();
      const Eigen::Vector2d a = v[parent.edge], b = v[(parent.edge + 1) % v.size()];
      const Eigen::Vector2d bm = a + 0.5 * (parent.u0 + parent.u1) * (b - a);
      const Eigen::Vector2d side(0.0, rho_);
      heading_len = (parent.h1 - parent.h0) * std::max((bm - side).norm(), (bm + side).norm());
    }
    double boundary_len;
    if (set.disk_radius > 0.0) {
      // An arc of angle w moves the circle centres by up to max(r, |a(beta_m)|) w / 2
      // (ArcCell), weighted kArcFirst times: each edge's branch and bound splits beta itself.
      const double beta = 0.5 * (parent.h0 + parent.h1), r = set.disk_radius;
      boundary_len = kArcFirst * (parent.u1 - parent.u0) *
                     std::max(r, std::hypot(r + rho_ * std::abs(std::cos(beta)), rho_ * std::sin(beta)));
    } else {
      const auto& v = scenario_.sensor.vertices();
      boundary_len = (v[(parent.edge + 1) % v.size()] - v[parent.edge]).norm() * (parent.u1 - parent.u0);
    }
    Piece a = parent, b = parent;
    a.parent = b.parent = index;
    if (heading_len >= boundary_len) {
      a.h1 = b.h0 = 0.5 * (parent.h0 + parent.h1);
    } else {
      a.u1 = b.u0 = 0.5 * (parent.u0 + parent.u1);
    }
    pieces_[index].alive = false;
    for (const Piece& c : {a, b}) children->push_back(AddPiece(c));
    return SplitResult::kSplit;
  }

  // Edges are first bounded by the interval bound alone; those on a relaxed optimum are then
  // tightened by branch and bound, which only raises them: every edge between consecutive
  // stages of a tour (a stage: the cells that may stand at one place of it), from the start and
  // back to it (or to the first stage) when the tour closes. Returns whether any was loose.
  bool TightenAlong(const std::vector<std::vector<int>>& stages) {
    if (stages.empty()) return false;
    bool changed = false;
    const auto tighten = [&](const std::vector<int>& from, const std::vector<int>& to) {
      for (const int x : from)
        for (const int y : to)
          if (x != y) changed = Tighten(x, y) || changed;
    };
    const std::vector<int> start{start_};
    if (start_ >= 0) tighten(start, stages.front());
    for (size_t k = 1; k < stages.size(); ++k) tighten(stages[k - 1], stages[k]);
    if (scenario_.closed()) tighten(stages.back(), scenario_.free_start ? stages.front() : start);
    return changed;
  }

  // A path through one configuration of each piece of a relaxed tour (a given start; the
  // pieces in order): each piece's centre configuration, moved by a compass search over every
  // visit's boundary parameter and heading (each within its own boundary, any heading: every
  // such configuration senses its target) to shorten the chain of Dubins paths joining them,
  // then flown and kept only if it re-flies sensing every target (core/sense.h). An open path
  // ends where it first senses the last of them. Returns that path, or an empty one.
  Path FlyThrough(const std::vector<int>& tour) const {
    const int m = static_cast<int>(tour.size());
    if (start_ < 0 || m == 0) return {};
    struct Visit {
      double u, psi, du, dpsi;
    };
    std::vector<Visit> visits;
    for (const int c : tour) {
      const Piece& p = pieces_[c];
      visits.push_back({0.5 * (p.u0 + p.u1), 0.5 * (p.h0 + p.h1), std::max(p.u1 - p.u0, 1e-3),
                        std::max(p.h1 - p.h0, 1e-3)});
    }
    const Pose start = scenario_.start;
    const auto pose = [&](int k) { return k < 0 || k >= m ? start : VisitPose(tour[k], visits[k].u, visits[k].psi); };
    // The legs into and out of visit k (the return leg only when the tour closes).
    const auto around = [&](int k) {
      double len = dubins::DubinsShortestLength(pose(k - 1), pose(k), rho_);
      if (k + 1 < m || scenario_.closed()) len += dubins::DubinsShortestLength(pose(k), pose(k + 1), rho_);
      return len;
    };
    // Steps from the cells' widths down to a thousandth of them: cells shrink round by round,
    // and the search of a later round starts nearer the optimum.
    for (double scale = 1.0, sweeps = 0; scale > 1e-3 && sweeps < 200; ++sweeps) {
      bool moved = false;
      for (int k = 0; k < m; ++k)
        for (const int param : {0, 1})
          for (const double sign : {1.0, -1.0}) {
            Visit& v = visits[k];
            const Visit before = v;
            const double here = around(k);
            (param == 0 ? v.u : v.psi) += sign * scale * (param == 0 ? v.du : v.dpsi);
            if (sets_[pieces_[tour[k]].set].disk_radius == 0.0) v.u = std::clamp(v.u, 0.0, 1.0);
            if (around(k) < here) {
              moved = true;
            } else {
              v = before;
            }
          }
      if (!moved) scale *= 0.5;
    }
    Path path(start, rho_);
    for (int k = 0; k < m + (scenario_.closed() ? 1 : 0); ++k) {
      const Pose from = pose(k - 1);
      path.Append(dubins::DubinsShortest(from, pose(k), rho_).ToPath(from));
    }
    const auto sensed = Sense(scenario_, path);
    double end = 0.0;
    for (const auto& s : sensed) {
      if (!s) return {};
      end = std::max(end, *s);
    }
    if (scenario_.closed()) return path;
    // Cut where the last target is first sensed (a hair beyond, for rounding), if it still
    // re-flies sensing every target.
    end += 1e-12 * end;
    Path cut(start, rho_);
    for (const Segment& seg : path.segments()) {
      const double left = end - cut.length();
      if (left <= 0.0) break;
      cut.Append(seg.kind, std::min(seg.length, left));
    }
    for (const auto& s : Sense(scenario_, cut))
      if (!s) return path;
    return cut;
  }

  bool Exact(int from, int to) const { return tight_[from][to] == kExact; }

  struct Solution {
    double lower = 0.0;
    bool complete = false;   // the search finished (lower is the relaxed optimum)
    bool stopped_by_time = false;
    bool stopped_by_memory = false;
    std::vector<int> pieces;  // the relaxed optimum's (or best partial) pieces, start excluded
    // With a given start, the next shortest relaxed tours that end elsewhere (a few, each below
    // the upper bound): their loose edges are tightened with the optimum's.
    std::vector<std::vector<int>> runners_up;
    std::vector<int> hopeless;  // cells every relaxed tour through which is >= the upper bound
    std::vector<std::pair<int, double>> first_lb;  // free start: new Piece::first_lb values
  };

  void RaiseFirstBounds(const std::vector<std::pair<int, double>>& bounds) {
    for (const auto& [c, lb] : bounds) pieces_[c].first_lb = std::max(pieces_[c].first_lb, lb);
  }

  // Drops cells no relaxed tour below the upper bound passes through (header).
  void Drop(const std::vector<int>& cells) {
    for (const int c : cells) pieces_[c].alive = false;
  }

  // The relaxed generalized TSP by best-first search over (first piece, visited sets, last
  // piece) with an admissible completion bound: every set still to visit is entered once, by
  // an edge no shorter than its least incoming one, and a closed tour's last edge enters the
  // start (or the first set).
  // `guess`: a value the optimum is likely no lower than (the last round's bound), only to
  // skip states early (SolveByDp).
  Solution Solve(const Clock::time_point& deadline, double upper, double guess) const;

 private:
  // The same optimum by dynamic programming over (visited sets, last cell) in arrays, for few
  // sets (Held and Karp); a free start runs it once per cell of the set it starts from.
  Solution SolveByDp(const std::vector<std::vector<int>>& members,
                     const std::vector<double>& in_min, double in_start, int first_set,
                     const Clock::time_point& deadline, double upper, double guess) const;

 public:

 private:
  int AddPiece(Piece p) {
    if (p.set >= 0) p.cell = CellGeometry(p);
    pieces_.push_back(p);
    weights_.emplace_back();
    tight_.emplace_back();
    return static_cast<int>(pieces_.size()) - 1;
  }

  void SetEdge(int from, int to) {
    const Piece& a = pieces_[from];
    const Piece& b = pieces_[to];
    double w = kInf;
    // Edges join cells of different sets, and a cell to the start only when the tour closes.
    if (a.alive && b.alive && a.set != b.set && (b.set >= 0 || scenario_.closed())) {
      w = IntervalLowerBound(a.cell, b.cell, rho_);
      // A cell's edges are never below its parent's: its configurations are its parent's.
      for (const int x : {from, a.parent})
        for (const int y : {to, b.parent})
          if (x >= 0 && y >= 0 && (x != from || y != to) &&
              y < static_cast<int>(weights_[x].size()) && weights_[x][y] < kInf)
            w = std::max(w, weights_[x][y]);
    }
    weights_[from][to] = w;
    tight_[from][to] = kLoose;
  }

  // Raises the edge to its branch-and-bound bound (EdgeLowerBound); false when it already was.
  bool Tighten(int from, int to) {
    if (tight_[from][to] != kLoose || !(weights_[from][to] < kInf)) return false;
    bool converged = false;
    const double w =
        EdgeLowerBound(pieces_[from].cell, pieces_[to].cell, rho_, options_.edge, &converged);
    tight_[from][to] = converged ? kExact : kTight;
    weights_[from][to] = std::max(weights_[from][to], w);
    return true;
  }

  void InitialPieces(int k, double ref) {
    const SensingSet& set = sets_[k];
    if (set.disk_radius > 0.0) {
      const int na = options_.arc_pieces, nh = options_.beta_pieces;
      for (int a = 0; a < na; ++a) {
        // Entry headings: within pi/2 of the inward normal, beta in [0, pi] (ArcCell).
        for (int h = 0; h < nh; ++h) {
          Piece p;
          p.set = k;
          p.u0 = ref + kTwoPi * a / na;
          p.u1 = ref + kTwoPi * (a + 1) / na;
          p.h0 = kPi * h / nh;
          p.h1 = kPi * (h + 1) / nh;
          AddPiece(p);
        }
      }
      return;
    }
    const auto& v = scenario_.sensor.vertices();
    const auto& normals = scenario_.sensor.normals();
    const int edges = static_cast<int>(v.size());
    const int ne = options_.edge_pieces, nh = options_.heading_pieces;
    for (int e = 0; e < edges; ++e) {
      // In the body frame a fixed target moves at db/ds = (-1 + u b_y, -u b_x) with turn rate
      // |u| <= 1/rho, so it crosses edge e (outward normal n) inward, db/ds . n < 0, only where
      // -n_x + u (n_x b_y - n_y b_x) < 0 for some |u| <= 1/rho, i.e. -n_x < |n_x b_y - n_y b_x| / rho;
      // the cross product is linear along the edge, largest in magnitude at a vertex. Edges no
      // target can enter through (the thesis rectangle's rear edge, n = (-1, 0)) hold no first
      // sensing; the front edge (n = (1, 0)) is where a target ahead enters.
      const Eigen::Vector2d& n = normals[e];
      const auto cross = [&n](const Eigen::Vector2d& b) { return std::abs(n.x() * b.y() - n.y() * b.x()); };
      if (-n.x() > std::max(cross(v[e]), cross(v[(e + 1) % edges])) / rho_ * (1.0 + 1e-9) + 1e-12)
        continue;
      for (int a = 0; a < ne; ++a)
        for (int h = 0; h < nh; ++h) {
          Piece p;
          p.set = k;
          p.edge = e;
          p.u0 = static_cast<double>(a) / ne;
          p.u1 = static_cast<double>(a + 1) / ne;
          p.h0 = ref + kTwoPi * h / nh;
          p.h1 = ref + kTwoPi * (h + 1) / nh;
          AddPiece(p);
        }
    }
  }

  // The configuration of piece `c`'s boundary at parameter u (a disk's circle angle, or the
  // fraction along a footprint edge, clamped to it) and psi (a footprint's heading; a disk's
  // beta, the heading u + pi/2 + beta), its sensed point moved inward by kInset of the set's
  // size so that rounding in re-flying keeps it sensed.
  Pose VisitPose(int c, double u, double psi) const {
    constexpr double kInset = 1e-6;
    const Piece& p = pieces_[c];
    const SensingSet& set = sets_[p.set];
    if (set.disk_radius > 0.0) {
      const double r = set.disk_radius * (1.0 - kInset);
      return {set.t.x() + r * std::cos(u), set.t.y() + r * std::sin(u), u + 0.5 * kPi + psi};
    }
    const auto& v = scenario_.sensor.vertices();
    const Eigen::Vector2d a = v[p.edge], b = v[(p.edge + 1) % v.size()];
    const Eigen::Vector2d body =
        a + std::clamp(u, 0.0, 1.0) * (b - a) - kInset * scenario_.sensor.reach() * scenario_.sensor.normals()[p.edge];
    const double cs = std::cos(psi), sn = std::sin(psi);
    return {set.t.x() - (cs * body.x() - sn * body.y()), set.t.y() - (sn * body.x() + cs * body.y()), psi};
  }

  // The cell of a piece: ArcCell or FootprintCell (edge_bound.h).
  Cell CellGeometry(const Piece& p) const {
    const SensingSet& set = sets_[p.set];
    if (set.disk_radius > 0.0)
      return ArcCell(set.t, set.disk_radius, p.u0, p.u1 - p.u0, p.h0, p.h1 - p.h0, rho_);
    const auto& v = scenario_.sensor.vertices();
    const Eigen::Vector2d a = v[p.edge], b = v[(p.edge + 1) % v.size()];
    return FootprintCell(set.t, a + p.u0 * (b - a), a + p.u1 * (b - a), p.h0,
                         std::min(p.h1 - p.h0, kTwoPi), rho_);
  }

  const Scenario& scenario_;
  const TourBoundOptions& options_;
  double memory_bytes_;
  double rho_ = 1.0;
  double cap_ = kInf;
  std::vector<SensingSet> sets_;
  std::vector<Piece> pieces_;
  std::vector<std::vector<double>> weights_;
  // An edge's state: its interval bound only; raised by the branch and bound; raised by a
  // branch and bound that closed to its tolerance (the edge is then the least length over its
  // cells but for that tolerance, and splitting its cells cannot raise it by more).
  static constexpr char kLoose = 0, kTight = 1, kExact = 2;
  std::vector<std::vector<char>> tight_;
  int computed_ = 0;
  int start_ = -1;
};

// The programme's path ending at state (mask, c), in the renumbered cells: each state's
// predecessor is a state of the mask without c's set whose cost plus the edge is the state's
// cost exactly (the sum that set it), back to a state of one set (the first).
std::vector<int> Backtrack(const std::vector<double>& cost, const std::vector<double>& w,
                           const std::vector<int>& set_of, int n, uint32_t mask, int c) {
  std::vector<int> path{c};
  while (mask & (mask - 1)) {
    const double g = cost[static_cast<size_t>(mask) * n + c];
    const uint32_t prev = mask & ~(1u << set_of[c]);
    int found = -1;
    for (int d = 0; d < n && found < 0; ++d)
      if ((prev >> set_of[d] & 1) && cost[static_cast<size_t>(prev) * n + d] + w[static_cast<size_t>(d) * n + c] == g)
        found = d;
    if (found < 0) break;
    path.push_back(found);
    mask = prev;
    c = found;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

Relaxation::Solution Relaxation::SolveByDp(const std::vector<std::vector<int>>& members,
                                           const std::vector<double>& in_min, double in_start,
                                           int first_set, const Clock::time_point& deadline,
                                           double upper, double guess) const {
  Solution sol;
  const int m = sets();
  const bool closed = scenario_.closed();
  // Live cells renumbered 0..n-1, grouped by set, and their edges in one dense matrix (rows
  // read contiguously by the inner loop).
  std::vector<int> cells, set_of, begin(m + 1, 0);
  for (int k = 0; k < m; ++k) {
    begin[k] = static_cast<int>(cells.size());
    for (int p : members[k]) {
      cells.push_back(p);
      set_of.push_back(k);
    }
  }
  begin[m] = static_cast<int>(cells.size());
  const int n = static_cast<int>(cells.size());
  std::vector<double> w(static_cast<size_t>(n) * n);
  for (int c = 0; c < n; ++c)
    for (int d = 0; d < n; ++d) w[static_cast<size_t>(c) * n + d] = weights_[cells[c]][cells[d]];
  const uint32_t full = (1u << m) - 1;
  // Completion bound of a state (mask, last set s), consistent and admissible: the rest of
  // the path enters every unvisited set k once, from s or another unvisited set, so by an edge
  // at least pair[j][k] (the least edge from set j to set k) for some such j; a closed tour's
  // last edge enters the start (or, with a free start, the run's first cell: added per run)
  // from an unvisited set, or from s when none is left. Moving on to a set k removes k from
  // the sources of the others (their minima only rise), and the edge taken is at least the
  // term it removes, so g + bound never falls along a path. Used to skip states that cannot
  // beat the best.
  std::vector<double> pair(static_cast<size_t>(m) * m, kInf);
  for (int c = 0; c < n; ++c)
    for (int d = 0; d < n; ++d) {
      double& v = pair[static_cast<size_t>(set_of[c]) * m + set_of[d]];
      v = std::min(v, w[static_cast<size_t>(c) * n + d]);
    }
  std::vector<double> rest((size_t{1} << m) * m, 0.0);
  std::vector<double> from_unvisited(m);  // least edge into k from an unvisited set
  for (uint32_t mask = 1; mask <= full; ++mask) {
    for (int k = 0; k < m; ++k) {
      double least = kInf;
      for (int j = 0; j < m; ++j)
        if (!(mask >> j & 1) && j != k) least = std::min(least, pair[static_cast<size_t>(j) * m + k]);
      from_unvisited[k] = least;
    }
    for (int s = 0; s < m; ++s) {
      if (!(mask >> s & 1)) continue;
      double h = 0.0;
      for (int k = 0; k < m; ++k)
        if (!(mask >> k & 1)) h += std::min(from_unvisited[k], pair[static_cast<size_t>(s) * m + k]);
      rest[static_cast<size_t>(mask) * m + s] = h;
    }
  }
  // The least edge from each set into the start (given start, closed) or into a run's first
  // cell, and the closing term of a state from it.
  std::vector<double> close_from(m, 0.0);
  std::vector<double> close_of((size_t{1} << m) * m, 0.0);
  const auto set_closing = [&](const auto& edge_into) {
    if (!closed) return;
    std::fill(close_from.begin(), close_from.end(), kInf);
    for (int c = 0; c < n; ++c) close_from[set_of[c]] = std::min(close_from[set_of[c]], edge_into(c));
    for (uint32_t mask = 1; mask <= full; ++mask) {
      double least = kInf;
      for (int j = 0; j < m; ++j)
        if (!(mask >> j & 1)) least = std::min(least, close_from[j]);
      for (int s = 0; s < m; ++s)
        close_of[static_cast<size_t>(mask) * m + s] = mask == full ? close_from[s] : least;
    }
  };
  if (first_set < 0) set_closing([&](int c) { return weights_[cells[c]][start_]; });
  // Where a search stops early, what its first states are known to need: every set but the
  // first is still entered, by at least its least incoming edge (and the start's, closed).
  double opening = closed && first_set < 0 ? in_start : 0.0;
  for (int k = 0; k < m; ++k)
    if (k != first_set) opening += in_min[k];
  std::vector<double> cost(static_cast<size_t>(n) << m);
  auto at = [n](uint32_t mask, int c) { return (static_cast<size_t>(mask) * n) + c; };
  double best = kInf;
  std::vector<int> best_tour;
  // With a given start, through[c]: least g + rest over the states that end at cell c: no
  // relaxed tour through c is shorter. States are skipped only at g + rest >= max(best, upper)
  // (the completion bound is consistent), so a cell whose through value is below the upper
  // bound has it exactly, and one at or above it has every tour through it at or above the
  // upper bound.
  const bool prune = std::isfinite(upper) && first_set < 0;
  std::vector<double> through(n, kInf);
  // A free start runs the programme once per cell of its first set, in the order of their
  // first_lb; a cell whose first_lb is at least the best tour so far holds no shorter tour.
  // Each run skips states at g + rest >= T, T = (1 + kFirstMargin) best
  // capped by `ceiling`, so every tour from its cell is at least min(the best it found, T at its
  // end: T only falls), the cell's new first_lb, which holds for its children (a child's tours
  // are no shorter than its parent's). The ceiling starts a margin above `guess` (the relaxed
  // optimum is likely no lower than the last round's), so that even the first runs skip
  // states; should no run find a tour below it, every first cell's tours are at least the
  // ceiling (kept as first_lb), and the runs are repeated with a ceiling twice as far above.
  std::vector<int> firsts =
      first_set >= 0 ? std::vector<int>(members[first_set].begin(), members[first_set].end())
                     : std::vector<int>{start_};
  std::stable_sort(firsts.begin(), firsts.end(),
                   [this](int x, int y) { return pieces_[x].first_lb < pieces_[y].first_lb; });
  double ceiling = first_set >= 0 && guess > 0.0 && std::isfinite(guess) ? guess * (1.0 + 2.0 * kFirstMargin) : kInf;
  std::unordered_map<int, double> first_lb;  // this call's new first_lb per first cell
  const auto lb_of = [&](int f) {
    const auto it = first_lb.find(f);
    return std::max(pieces_[f].first_lb, it == first_lb.end() ? 0.0 : it->second);
  };
  const auto threshold = [&] {
    return prune ? std::max(best, upper) : std::min(best * (1.0 + kFirstMargin), ceiling);
  };
  for (double margin = 2.0 * kFirstMargin;; margin *= 2.0) {
    for (const int first : firsts) {
      if (first_set >= 0 && !(lb_of(first) < std::min(best, ceiling))) continue;
      if (Clock::now() > deadline) {
        sol.stopped_by_time = true;
        break;
      }
      double run_best = kInf;
      std::fill(cost.begin(), cost.end(), kInf);
      uint32_t first_mask = 0;
      int fc = -1;
      if (first_set >= 0) {
        first_mask = 1u << first_set;
        fc = static_cast<int>(std::find(cells.begin(), cells.end(), first) - cells.begin());
        cost[at(first_mask, fc)] = 0.0;
        set_closing([&](int c) { return w[static_cast<size_t>(c) * n + fc]; });
      } else {
        for (int c = 0; c < n; ++c) cost[at(1u << set_of[c], c)] = weights_[start_][cells[c]];
      }
      for (uint32_t mask = 1; mask <= full && !sol.stopped_by_time; ++mask) {
        if ((mask & first_mask) != first_mask) continue;
        // A run over many sets takes long: the clock is read within it too, and a run cut
        // short leaves its cell's first_lb as it was.
        if ((mask & 1023) == 0 && Clock::now() > deadline) sol.stopped_by_time = true;
        for (int c = 0; c < n; ++c) {
          if (!(mask >> set_of[c] & 1)) continue;
          const double g = cost[at(mask, c)];
          const size_t state = static_cast<size_t>(mask) * m + set_of[c];
          const double h = rest[state] + close_of[state];
          if (!(g + h < threshold())) continue;
          if (prune) through[c] = std::min(through[c], g + h);
          if (mask == full) {
            const double total =
                g + (closed ? (first_set >= 0 ? w[static_cast<size_t>(c) * n + fc] : weights_[cells[c]][start_]) : 0.0);
            run_best = std::min(run_best, total);
            if (total < best) {
              best = total;
              best_tour = Backtrack(cost, w, set_of, n, mask, c);
              for (int& k : best_tour) k = cells[k];
            }
            continue;
          }
          const double* row = w.data() + static_cast<size_t>(c) * n;
          for (int k = 0; k < m; ++k) {
            if (mask >> k & 1) continue;
            double* slot = cost.data() + at(mask | (1u << k), 0);
            for (int d = begin[k]; d < begin[k + 1]; ++d) slot[d] = std::min(slot[d], g + row[d]);
          }
        }
      }
      if (first_set >= 0 && !sol.stopped_by_time)
        first_lb[first] = std::max(lb_of(first), std::min(run_best, threshold()));
    }
    if (sol.stopped_by_time || std::isfinite(best) || !std::isfinite(ceiling)) break;
    ceiling = guess * (1.0 + 2.0 * margin);
    if (margin > 1.0) ceiling = kInf;
  }
  for (const auto& [f, lb] : first_lb) sol.first_lb.emplace_back(f, lb);
  if (sol.stopped_by_time) {
    // Some first cells were not searched: the least completion bound over them is what is
    // known (their tours are at least their in_min sum, and at least their first_lb).
    double least = best;
    for (const int f : firsts) least = std::min(least, std::max(lb_of(f), opening));
    sol.lower = least;
  } else {
    // Every first cell's tours are at least min(best, ceiling) (a tour found may close above
    // the ceiling, its runs having skipped nothing below it).
    sol.lower = std::min(best, ceiling);
    sol.complete = true;
    if (prune)
      for (int c = 0; c < n; ++c)
        if (through[c] >= upper) sol.hopeless.push_back(cells[c]);
  }
  sol.pieces = best_tour;
  if (first_set < 0 && sol.complete) {
    std::vector<std::pair<double, int>> ends;
    for (int c = 0; c < n; ++c) {
      const double g = cost[at(full, c)];
      const double total = g + (closed ? weights_[cells[c]][start_] : 0.0);
      if (total < upper && total > best) ends.emplace_back(total, c);
    }
    const size_t keep = std::min<size_t>(ends.size(), kRunnersUp);
    std::partial_sort(ends.begin(), ends.begin() + keep, ends.end());
    for (size_t e = 0; e < keep; ++e) {
      std::vector<int> tour = Backtrack(cost, w, set_of, n, full, ends[e].second);
      for (int& k : tour) k = cells[k];
      sol.runners_up.push_back(tour);
    }
  }
  return sol;
}

Relaxation::Solution Relaxation::Solve(const Clock::time_point& deadline, double upper,
                                       double guess) const {
  Solution sol;
  const int m = sets();
  if (m == 0) {
    sol.complete = true;
    return sol;
  }
  const bool closed = scenario_.closed();
  std::vector<std::vector<int>> members(m);
  std::vector<int> live;
  for (int i = 0; i < total_pieces(); ++i) {
    if (!pieces_[i].alive) continue;
    live.push_back(i);
    if (pieces_[i].set >= 0) members[pieces_[i].set].push_back(i);
  }
  // Least edge into each set, and into the start.
  std::vector<double> in_min(m, kInf);
  double in_start = kInf;
  for (const int i : live) {
    const double* row = weights_[i].data();
    for (int k = 0; k < m; ++k) {
      double least = in_min[k];
      for (const int j : members[k]) least = std::min(least, row[j]);
      in_min[k] = least;
    }
    if (start_ >= 0) in_start = std::min(in_start, row[start_]);
  }
  int first_set = -1;  // free start: the tour is taken to begin at this set's entry
  if (scenario_.free_start) {
    first_set = 0;
    for (int k = 1; k < m; ++k)
      if (members[k].size() < members[first_set].size()) first_set = k;
  }
  // The programme's arrays: costs per (mask, cell), two per (mask, set), the dense edge matrix.
  const double dp_bytes = sizeof(double) * (static_cast<double>(live_cells()) * std::ldexp(1.0, m) +
                                            2.0 * m * std::ldexp(1.0, m) +
                                            static_cast<double>(live_cells()) * live_cells());
  if (m <= kDpMaxSets && (static_cast<int64_t>(live_cells()) << m) <= kDpMaxStates && Fits(dp_bytes))
    return SolveByDp(members, in_min, in_start, first_set, deadline, upper, guess);
  const uint64_t full = (m >= 64) ? ~uint64_t{0} : ((uint64_t{1} << m) - 1);

  struct Node {
    double g, f;
    int parent;
    int piece;    // last piece
    int first;    // free start: the first piece
    uint64_t mask;
    bool done;    // closed: the return edge is included
  };
  std::vector<Node> nodes;
  auto better = [&nodes](int a, int b) { return nodes[a].f > nodes[b].f; };
  std::priority_queue<int, std::vector<int>, decltype(better)> open(better);
  struct Key {
    uint64_t mask;
    int piece, first;
    bool operator==(const Key& o) const { return mask == o.mask && piece == o.piece && first == o.first; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return std::hash<uint64_t>()(k.mask * 0x9E3779B97F4A7C15ull ^ (uint64_t(k.piece) << 20) ^ uint64_t(k.first));
    }
  };
  std::unordered_map<Key, double, KeyHash> best_g;
  auto heuristic = [&](uint64_t mask) {
    double h = 0.0;
    for (int k = 0; k < m; ++k)
      if (!(mask >> k & 1)) h += in_min[k];
    if (closed) h += scenario_.free_start ? in_min[first_set] : in_start;
    return h;
  };
  auto push = [&](double g, int parent, int piece, int first, uint64_t mask, bool done) {
    if (!(g < kInf)) return;
    if (!done) {
      auto [it, inserted] = best_g.try_emplace(Key{mask, piece, first}, g);
      if (!inserted) {
        if (it->second <= g) return;
        it->second = g;
      }
    }
    const double f = done ? g : g + heuristic(mask);
    if (!(f < kInf)) return;
    nodes.push_back({g, f, parent, piece, first, mask, done});
    open.push(static_cast<int>(nodes.size()) - 1);
  };
  if (scenario_.free_start) {
    for (int p : members[first_set]) push(0.0, -1, p, p, uint64_t{1} << first_set, m == 1);
  } else {
    push(0.0, -1, start_, -1, 0, false);
  }
  int64_t pops = 0;
  while (!open.empty()) {
    const int id = open.top();
    const Node node = nodes[id];
    if (node.done || (!closed && node.mask == full)) {
      sol.lower = node.f;
      sol.complete = true;
      for (int k = id; k >= 0; k = nodes[k].parent)
        if (pieces_[nodes[k].piece].set >= 0 &&
            (nodes[k].parent < 0 || nodes[nodes[k].parent].piece != nodes[k].piece))
          sol.pieces.push_back(nodes[k].piece);
      std::reverse(sol.pieces.begin(), sol.pieces.end());
      return sol;
    }
    // A node, its queue entry, and its hash entry (key, value and the bucket's pointers).
    constexpr double kNodeBytes = sizeof(Node) + sizeof(int) + sizeof(Key) + sizeof(double) + 2 * sizeof(void*);
    const bool out_of_memory = !Fits(kNodeBytes * static_cast<double>(nodes.size()));
    if (static_cast<int64_t>(nodes.size()) >= options_.max_states || out_of_memory ||
        ((++pops & 1023) == 0 && Clock::now() > deadline)) {
      sol.stopped_by_time = Clock::now() > deadline;
      sol.stopped_by_memory = out_of_memory;
      sol.lower = node.f;  // no completion of any open node is shorter
      for (int k = id; k >= 0; k = nodes[k].parent)
        if (pieces_[nodes[k].piece].set >= 0) sol.pieces.push_back(nodes[k].piece);
      std::reverse(sol.pieces.begin(), sol.pieces.end());
      return sol;
    }
    open.pop();
    {
      auto it = best_g.find(Key{node.mask, node.piece, node.first});
      if (it != best_g.end() && it->second < node.g) continue;  // superseded
    }
    if (node.mask == full) {  // closed: return to the start or the first piece
      const int to = scenario_.free_start ? node.first : start_;
      push(node.g + weights_[node.piece][to], id, to, node.first, node.mask, true);
      continue;
    }
    for (int k = 0; k < m; ++k) {
      if (node.mask >> k & 1) continue;
      for (int p : members[k])
        push(node.g + weights_[node.piece][p], id, p, node.first, node.mask | (uint64_t{1} << k),
             false);
    }
  }
  // Nothing reachable: every completion is infinite (cannot happen with finite edges).
  sol.lower = kInf;
  sol.complete = true;
  return sol;
}

}  // namespace

TourBound TourLowerBound(const Scenario& scenario, const TourBoundOptions& options,
                         double upper_bound, double time_limit_s, double memory_limit_mb) {
  TourBound out;
  out.upper_bound = upper_bound;
  const auto t0 = Clock::now();
  try {
    scenario.Validate();
  } catch (const InputError& e) {
    out.status = PlanStatus::kInvalidInput;
    out.message = e.what();
    return out;
  }
  if (const std::string error = OptionsError(options); !error.empty()) {
    out.status = PlanStatus::kInvalidInput;
    out.message = "bound: " + error;
    return out;
  }
  if (!(time_limit_s > 0.0)) {
    out.status = PlanStatus::kInvalidInput;
    out.message = "bound: time limit must be positive";
    return out;
  }
  if (!(memory_limit_mb >= 0.0) || !std::isfinite(memory_limit_mb)) {
    out.status = PlanStatus::kInvalidInput;
    out.message = "bound: memory limit must be non-negative";
    return out;
  }
  if (scenario.targets.size() > 63) {
    out.status = PlanStatus::kInvalidInput;
    out.message = "bound: at most 63 targets";
    return out;
  }
  const auto deadline = std::isfinite(time_limit_s)
                            ? t0 + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(time_limit_s))
                            : Clock::time_point::max();
  const auto elapsed = [&t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const double memory_mb = memory_limit_mb > 0.0 ? memory_limit_mb : DefaultMemoryLimitMb();
  Relaxation relax(scenario, options, memory_mb * 1024.0 * 1024.0);
  const double gap_target = 1.0 + options.gap_tolerance;
  for (;;) {
    upper_bound = out.upper_bound;
    relax.ComputeEdges();
    const auto sol = relax.Solve(deadline, upper_bound, out.lower_bound);
    // Cells dropped earlier held no tour below the upper bound, a path's length (header).
    const double lower = std::min({sol.lower, relax.cap(), upper_bound});
    if (lower > out.lower_bound || out.progress.empty()) {
      out.lower_bound = std::max(out.lower_bound, lower);
      out.order.clear();
      for (int p : sol.pieces) out.order.push_back(relax.PieceTarget(p));
      out.progress.push_back({elapsed(), out.lower_bound, out.upper_bound});
    }
    if (upper_bound <= out.lower_bound * gap_target) {
      out.status = PlanStatus::kOk;
      break;
    }
    if (relax.sets() == 0) {  // the start senses every target: the empty path is optimal
      out.status = PlanStatus::kOk;
      break;
    }
    if (sol.stopped_by_time || Clock::now() > deadline) {
      out.status = PlanStatus::kTimeLimit;
      break;
    }
    if (!sol.complete) {
      out.status = sol.stopped_by_memory ? PlanStatus::kMemoryLimit : PlanStatus::kNodeLimit;
      out.message = sol.stopped_by_memory ? "bound: memory limit reached" : "bound: max_states reached";
      break;
    }
    if (sol.lower >= relax.cap()) {
      out.status = PlanStatus::kStepLimit;
      out.message = "bound: capped at 2 pi turn radii (a sensing set can hold a whole closed tour)";
      break;
    }
    if (out.rounds >= options.max_rounds) {
      out.status = PlanStatus::kStepLimit;
      out.message = "bound: max_rounds reached";
      break;
    }
    relax.Drop(sol.hopeless);
    relax.RaiseFirstBounds(sol.first_lb);
    std::vector<std::vector<int>> stages;
    for (const int p : sol.pieces) stages.push_back({p});
    // A relaxed optimum through edges still at their interval bound is tightened and solved
    // again before its cells are split: tightening often lifts such a tour far above the next
    // one, and splitting its cells would refine where no short tour lies. A free start's solve
    // runs a programme per cell of its first set, too many to repeat per tightening: there the
    // tour is tightened and split in the same round.
    const bool loose = relax.TightenAlong(stages);
    // The runners-up are only tightened: the optimum alone decides what is solved again or split.
    for (const auto& tour : sol.runners_up) {
      std::vector<std::vector<int>> other;
      for (const int p : tour) other.push_back({p});
      relax.TightenAlong(other);
    }
    if (loose && !scenario.free_start) continue;
    ++out.rounds;
    // A path through the relaxed optimum's cells: as they shrink it approaches the optimum,
    // and a shorter upper bound drops more cells.
    if (Path path = relax.FlyThrough(sol.pieces); !path.empty() && path.length() < out.upper_bound) {
      out.upper_bound = path.length();
      out.upper_path = std::move(path);
      out.progress.push_back({elapsed(), out.lower_bound, out.upper_bound});
    }
    Relaxation::SplitResult split = Relaxation::SplitResult::kSplit;
    for (size_t k = 0; k < stages.size(); ++k) {
      auto& stage = stages[k];
      // An open path's last cell has one edge, into it: when that edge is already the least
      // length over the whole cell, splitting the cell cannot raise the relaxed optimum.
      if (!scenario.closed() && k + 1 == stages.size() && k > 0 &&
          relax.Exact(sol.pieces[k - 1], sol.pieces[k]))
        continue;
      std::vector<int> children;
      if (const auto r = relax.Split(stage.front(), &children); r != Relaxation::SplitResult::kSplit)
        split = r;
      if (!children.empty()) stage = children;
    }
    if (split == Relaxation::SplitResult::kMemory) {
      out.status = PlanStatus::kMemoryLimit;
      out.message = "bound: memory limit reached";
      break;
    }
    if (split == Relaxation::SplitResult::kMaxCells) {
      out.status = PlanStatus::kNodeLimit;
      out.message = "bound: max_cells reached";
      break;
    }
    // The next relaxed optimum most likely runs through the children in the same order: their
    // edges are tightened now rather than found loose by the next solve.
    relax.ComputeEdges();
    relax.TightenAlong(stages);
  }
  out.cells = relax.live_cells();
  return out;
}

}  // namespace sensepath::bounds
