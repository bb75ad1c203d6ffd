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
  set.Add("heading_pieces", &heading_pieces,
          "heading intervals per boundary piece in the first partition", 1, 4096);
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
constexpr int kDpMaxSets = 12;
constexpr int64_t kDpMaxStates = int64_t{1} << 24;
// With a given start, the next shortest relaxed tours (by their last cell) whose loose edges are
// tightened beside the optimum's: each solve then finds fewer loose edges left (on the thesis
// scenarios 4 to 16 of them gave 10 to 20 % more rounds in a time limit than none; 64, fewer).
constexpr size_t kRunnersUp = 8;
// A free start's per-cell runs skip states this fraction above the best tour so far, so that
// each run leaves its cell a bound that later rounds can skip it by.
constexpr double kFirstMargin = 0.01;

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
  double h0 = 0.0, h1 = 0.0;  // headings
  int parent = -1;
  bool alive = true;
  // A free start's first set: no relaxed tour starting at this cell is shorter (SolveByDp).
  double first_lb = 0.0;
  Cell cell;
};

class Relaxation {
 public:
  Relaxation(const Scenario& s, const TourBoundOptions& o) : scenario_(s), options_(o) {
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

  // Splits a piece in two along its widest parameter, appending the children to `children`;
  // returns false when the cap on cells is reached.
  bool Split(int index, std::vector<int>* children) {
    if (live_cells() + 1 > options_.max_cells) return false;
    const Piece parent = pieces_[index];
    const SensingSet& set = sets_[parent.set];
    // Split the parameter that widens the cell more: a heading interval w moves a disk cell's
    // circle centres by up to rho w / 2 and a footprint cell's by up to |b -+ rho e_y| w / 2
    // (CellGeometry), a boundary piece by half its length.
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
      boundary_len = set.disk_radius * (parent.u1 - parent.u0);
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
    for (Piece* c : {&a, &b}) {
      if (set.disk_radius > 0.0) {
        // Entry headings of the child's arc: into the disk or along it.
        c->h0 = std::max(c->h0, c->u0 + 0.5 * kPi);
        c->h1 = std::min(c->h1, c->u1 + 1.5 * kPi);
        if (c->h0 > c->h1) continue;  // no entry configuration
      }
      children->push_back(AddPiece(*c));
    }
    return true;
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
  Solution Solve(const Clock::time_point& deadline, double upper) const;

 private:
  // The same optimum by dynamic programming over (visited sets, last cell) in arrays, for few
  // sets (Held and Karp); a free start runs it once per cell of the set it starts from.
  Solution SolveByDp(const std::vector<std::vector<int>>& members,
                     const std::vector<double>& in_min, double in_start, int first_set,
                     const Clock::time_point& deadline, double upper) const;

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
    const int nh = options_.heading_pieces;
    if (set.disk_radius > 0.0) {
      const int na = options_.arc_pieces;
      for (int a = 0; a < na; ++a) {
        const double u0 = ref + kTwoPi * a / na, u1 = ref + kTwoPi * (a + 1) / na;
        // Entry headings: within pi/2 of the inward normal at some point of the arc.
        const double lo = u0 + 0.5 * kPi, hi = u1 + 1.5 * kPi;
        for (int h = 0; h < nh; ++h) {
          Piece p;
          p.set = k;
          p.u0 = u0;
          p.u1 = u1;
          p.h0 = lo + (hi - lo) * h / nh;
          p.h1 = lo + (hi - lo) * (h + 1) / nh;
          AddPiece(p);
        }
      }
      return;
    }
    const auto& v = scenario_.sensor.vertices();
    const auto& normals = scenario_.sensor.normals();
    const int edges = static_cast<int>(v.size());
    const int ne = options_.edge_pieces;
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
  // fraction along a footprint edge, clamped to it) with heading psi, its sensed point moved
  // inward by kInset of the set's size so that rounding in re-flying keeps it sensed.
  Pose VisitPose(int c, double u, double psi) const {
    constexpr double kInset = 1e-6;
    const Piece& p = pieces_[c];
    const SensingSet& set = sets_[p.set];
    if (set.disk_radius > 0.0) {
      const double r = set.disk_radius * (1.0 - kInset);
      return {set.t.x() + r * std::cos(u), set.t.y() + r * std::sin(u), psi};
    }
    const auto& v = scenario_.sensor.vertices();
    const Eigen::Vector2d a = v[p.edge], b = v[(p.edge + 1) % v.size()];
    const Eigen::Vector2d body =
        a + std::clamp(u, 0.0, 1.0) * (b - a) - kInset * scenario_.sensor.reach() * scenario_.sensor.normals()[p.edge];
    const double cs = std::cos(psi), sn = std::sin(psi);
    return {set.t.x() - (cs * body.x() - sn * body.y()), set.t.y() - (sn * body.x() + cs * body.y()), psi};
  }

  // The disk of positions and the heading interval of a piece.
  //  * Disk of radius r about t, arc of half-angle h <= pi/2 about angle m: inside the disk of
  //    centre t + r cos(h) u(m) and radius r sin(h) (the chord's disk), else the whole disk.
  //  * Footprint: FootprintCell (edge_bound.h).
  Cell CellGeometry(const Piece& p) const {
    const SensingSet& set = sets_[p.set];
    Cell c;
    c.heading_lo = p.h0;
    c.heading_width = std::min(p.h1 - p.h0, kTwoPi);
    if (set.disk_radius > 0.0) {
      const double h = 0.5 * (p.u1 - p.u0), m = 0.5 * (p.u0 + p.u1);
      if (h <= 0.5 * kPi) {
        c.center = set.t + set.disk_radius * std::cos(h) * Eigen::Vector2d(std::cos(m), std::sin(m));
        c.radius = set.disk_radius * std::sin(h);
      } else {
        c.center = set.t;
        c.radius = set.disk_radius;
      }
    } else {
      const auto& v = scenario_.sensor.vertices();
      const Eigen::Vector2d a = v[p.edge], b = v[(p.edge + 1) % v.size()];
      return FootprintCell(set.t, a + p.u0 * (b - a), a + p.u1 * (b - a), p.h0,
                           c.heading_width, rho_);
    }
    c.radius *= 1.0 + 1e-12;
    return c;
  }

  const Scenario& scenario_;
  const TourBoundOptions& options_;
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

Relaxation::Solution Relaxation::SolveByDp(const std::vector<std::vector<int>>& members,
                                           const std::vector<double>& in_min, double in_start,
                                           int first_set, const Clock::time_point& deadline,
                                           double upper) const {
  Solution sol;
  const int m = sets();
  const bool closed = scenario_.closed();
  // Live cells renumbered 0..n-1, grouped by set.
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
  const uint32_t full = (1u << m) - 1;
  // Completion bound of a mask: every unvisited set is entered once, and a closed tour's last
  // edge enters the start (or the first set); used to skip states that cannot beat the best.
  std::vector<double> rest(size_t{1} << m, 0.0);
  for (uint32_t mask = 0; mask <= full; ++mask) {
    double h = closed ? (first_set >= 0 ? in_min[first_set] : in_start) : 0.0;
    for (int k = 0; k < m; ++k)
      if (!(mask >> k & 1)) h += in_min[k];
    rest[mask] = h;
  }
  std::vector<double> cost(static_cast<size_t>(n) << m);
  std::vector<int> from(static_cast<size_t>(n) << m);
  auto at = [n](uint32_t mask, int c) { return (static_cast<size_t>(mask) * n) + c; };
  double best = kInf;
  std::vector<int> best_tour;
  // With a given start, through[c]: least g + rest over the states that end at cell c: no
  // relaxed tour through c is shorter. States are skipped only at g + rest >= max(best, upper)
  // (rest is consistent: an edge into set k is at least in_min[k]), so a cell whose through
  // value is below the upper bound has it exactly, and one at or above it has every tour
  // through it at or above the upper bound.
  const bool prune = std::isfinite(upper) && first_set < 0;
  std::vector<double> through(n, kInf);
  // A free start runs the programme once per cell of its first set, in the order of their
  // first_lb; a cell whose first_lb is at least the best tour so far holds no shorter tour, nor
  // do the cells after it. Each run skips states at g + rest >= (1 + kFirstMargin) best, so every
  // tour from its cell is at least min(the best it found, that threshold at its end: the
  // threshold only falls), the cell's new first_lb, which holds for its children (a child's
  // tours are no shorter than its parent's).
  std::vector<int> firsts =
      first_set >= 0 ? std::vector<int>(members[first_set].begin(), members[first_set].end())
                     : std::vector<int>{start_};
  std::stable_sort(firsts.begin(), firsts.end(),
                   [this](int x, int y) { return pieces_[x].first_lb < pieces_[y].first_lb; });
  const auto threshold = [&] { return prune ? std::max(best, upper) : best * (1.0 + kFirstMargin); };
  for (const int first : firsts) {
    if (first_set >= 0 && !(pieces_[first].first_lb < best)) break;
    if (Clock::now() > deadline) {
      sol.stopped_by_time = true;
      break;
    }
    double run_best = kInf;
    std::fill(cost.begin(), cost.end(), kInf);
    uint32_t first_mask = 0;
    if (first_set >= 0) {
      first_mask = 1u << first_set;
      const int c = static_cast<int>(std::find(cells.begin(), cells.end(), first) - cells.begin());
      cost[at(first_mask, c)] = 0.0;
      from[at(first_mask, c)] = -1;
    } else {
      for (int c = 0; c < n; ++c) {
        cost[at(1u << set_of[c], c)] = weights_[start_][cells[c]];
        from[at(1u << set_of[c], c)] = -1;
      }
      first_mask = 0;
    }
    for (uint32_t mask = 1; mask <= full; ++mask) {
      if ((mask & first_mask) != first_mask) continue;
      for (int c = 0; c < n; ++c) {
        if (!(mask >> set_of[c] & 1)) continue;
        const double g = cost[at(mask, c)];
        if (!(g + rest[mask] < threshold())) continue;
        if (prune) through[c] = std::min(through[c], g + rest[mask]);
        const int pc = cells[c];
        if (mask == full) {
          const double total = g + (closed ? weights_[pc][first_set >= 0 ? first : start_] : 0.0);
          run_best = std::min(run_best, total);
          if (total < best) {
            best = total;
            best_tour.clear();
            uint32_t mm = mask;
            for (int k = c; k >= 0;) {
              best_tour.push_back(cells[k]);
              const int prev = from[at(mm, k)];
              mm &= ~(1u << set_of[k]);
              k = prev;
            }
            std::reverse(best_tour.begin(), best_tour.end());
          }
          continue;
        }
        const double* row = weights_[pc].data();
        for (int k = 0; k < m; ++k) {
          if (mask >> k & 1) continue;
          const uint32_t next = mask | (1u << k);
          for (int d = begin[k]; d < begin[k + 1]; ++d) {
            const double v = g + row[cells[d]];
            double& slot = cost[at(next, d)];
            if (v < slot) {
              slot = v;
              from[at(next, d)] = c;
            }
          }
        }
      }
    }
    if (first_set >= 0) sol.first_lb.emplace_back(first, std::min(run_best, threshold()));
  }
  if (sol.stopped_by_time) {
    // Some first cells were not searched: the least completion bound over them is what is
    // known (their tours are at least their in_min sum).
    sol.lower = std::min(best, rest[first_set >= 0 ? (1u << first_set) : 0u]);
  } else {
    sol.lower = best;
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
      std::vector<int> tour;
      uint32_t mm = full;
      for (int k = ends[e].second; k >= 0;) {
        tour.push_back(cells[k]);
        const int prev = from[at(mm, k)];
        mm &= ~(1u << set_of[k]);
        k = prev;
      }
      std::reverse(tour.begin(), tour.end());
      sol.runners_up.push_back(tour);
    }
  }
  return sol;
}

Relaxation::Solution Relaxation::Solve(const Clock::time_point& deadline, double upper) const {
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
  if (m <= kDpMaxSets && (static_cast<int64_t>(live_cells()) << m) <= kDpMaxStates)
    return SolveByDp(members, in_min, in_start, first_set, deadline, upper);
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
    if (static_cast<int64_t>(nodes.size()) >= options_.max_states ||
        ((++pops & 1023) == 0 && Clock::now() > deadline)) {
      sol.stopped_by_time = Clock::now() > deadline;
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
                         double upper_bound, double time_limit_s) {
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
  Relaxation relax(scenario, options);
  const double gap_target = 1.0 + options.gap_tolerance;
  for (;;) {
    upper_bound = out.upper_bound;
    relax.ComputeEdges();
    const auto sol = relax.Solve(deadline, upper_bound);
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
      out.status = PlanStatus::kNodeLimit;
      out.message = "bound: max_states reached";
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
    bool split = true;
    for (size_t k = 0; k < stages.size(); ++k) {
      auto& stage = stages[k];
      // An open path's last cell has one edge, into it: when that edge is already the least
      // length over the whole cell, splitting the cell cannot raise the relaxed optimum.
      if (!scenario.closed() && k + 1 == stages.size() && k > 0 &&
          relax.Exact(sol.pieces[k - 1], sol.pieces[k]))
        continue;
      std::vector<int> children;
      split = relax.Split(stage.front(), &children) && split;
      if (!children.empty()) stage = children;
    }
    if (!split) {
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
