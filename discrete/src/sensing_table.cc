#include "sensepath/discrete/sensing_table.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <mutex>
#include <sstream>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "sensepath/core/sense.h"

namespace sensepath::discrete {
namespace {

constexpr uint8_t kUnreached = 255;
// Grows the footprint of level 0 (and of a step's sweep) by 1e-9 R_t, so that one table is a
// lower bound for every footprint whose vertices agree with its own to the cache key's 10 digits.
constexpr double kFootprintSlack = 1e-9;
constexpr char kMagic[8] = {'S', 'P', 'V', 'T', 'A', 'B', '0' + SensingTable::kCodeVersion / 10,
                            '0' + SensingTable::kCodeVersion % 10};

// Where tables are kept between processes: $SENSEPATH_CACHE_DIR, else $XDG_CACHE_HOME/sensepath,
// else ~/.cache/sensepath; SENSEPATH_CACHE_DIR=off keeps them in memory only.
std::filesystem::path CacheDir() {
  if (const char* d = std::getenv("SENSEPATH_CACHE_DIR")) {
    if (std::string(d) == "off" || *d == 0) return {};
    return d;
  }
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "sensepath";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "sensepath";
  return {};
}

}  // namespace

bool SensingTable::Load(const std::string& path, const std::string& key) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  const bool sized = ::fstat(fd, &st) == 0 && st.st_size > 0;
  const size_t size = sized ? static_cast<size_t>(st.st_size) : 0;
  void* p = sized ? ::mmap(nullptr, size, PROT_READ, MAP_SHARED, fd, 0) : MAP_FAILED;
  ::close(fd);
  if (p == MAP_FAILED) return false;
  std::shared_ptr<const void> mapping(p, [size](const void* q) { ::munmap(const_cast<void*>(q), size); });
  const char* data = static_cast<const char*>(p);
  size_t at = 0;
  auto read = [&](void* out, size_t n) {
    if (size - at < n) return false;
    std::memcpy(out, data + at, n);
    at += n;
    return true;
  };
  char magic[8];
  uint64_t key_size = 0, n = 0, bytes = 0;
  int32_t max_level = 0;
  int codes[9];
  if (!read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0 || !read(&key_size, sizeof key_size) ||
      key_size != key.size() || size - at < key_size || std::memcmp(data + at, key.data(), key_size) != 0)
    return false;
  at += key_size;
  if (!read(&n, sizeof n) || !read(&max_level, sizeof max_level) || !read(codes, sizeof codes) ||
      !read(&bytes, sizeof bytes))
    return false;
  // Whatever the file holds, Steps() must stay inside it: the raster it was built for, and a
  // stored state for every look-back code.
  const uint64_t per_state = n * n;
  if (n != static_cast<uint64_t>(n_) || bytes != size - at || bytes % per_state != 0) return false;
  for (int code : codes)
    if (code < 0 || static_cast<uint64_t>(code >> 1) >= bytes / per_state) return false;
  std::memcpy(state_code_, codes, sizeof codes);
  max_level_ = max_level;
  levels_ = reinterpret_cast<const uint8_t*>(data + at);
  bytes_ = bytes;
  mapping_ = std::move(mapping);
  return true;
}

void SensingTable::Save(const std::string& path, const std::string& key) const {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return;
    const uint64_t key_size = key.size(), n = static_cast<uint64_t>(n_), bytes = bytes_;
    const int32_t max_level = max_level_;
    out.write(kMagic, 8);
    out.write(reinterpret_cast<const char*>(&key_size), sizeof key_size);
    out.write(key.data(), static_cast<std::streamsize>(key.size()));
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(reinterpret_cast<const char*>(&max_level), sizeof max_level);
    out.write(reinterpret_cast<const char*>(state_code_), sizeof state_code_);
    out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    out.write(reinterpret_cast<const char*>(levels_), static_cast<std::streamsize>(bytes));
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      return;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);  // atomic: concurrent writers leave one whole file
  if (ec) std::remove(tmp.c_str());
}

SensingTable::SensingTable(const Config& config, const Footprint& sensor, const std::string& file,
                           const std::string& key)
    : config_(config) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c = config.cell, e = config.extent;
  n_ = static_cast<int>(std::ceil(2.0 * e / c));
  inv_cell_ = 1.0 / c;
  ds_ = config.step_rad;
  reach_ = sensor.reach();
  if (!file.empty() && Load(file, key)) {
    loaded_ = true;
    build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return;
  }
  const TreeGeometry g(1.0, config.step_rad,
                       config.pruned ? TreeShape::kPruned : TreeShape::kFull);
  const Move mv[3] = {Move::kLeft, Move::kRight, Move::kStraight};
  constexpr int kL = 0, kR = 1, kS = 2;

  // Stored look-back states (last, before) and the code of every state: stored index * 2 +
  // mirrored. A state with opposite turns (L after R within two steps) never occurs in the
  // pruned tree; it maps to (last, S), whose moves are a superset, so the bound stays a bound.
  std::vector<std::pair<int, int>> reps;
  bool symmetric = true;
  for (const auto& v : sensor.vertices()) {
    bool found = false;
    for (const auto& w : sensor.vertices())
      found = found || (std::abs(w.x() - v.x()) < 1e-9 && std::abs(w.y() + v.y()) < 1e-9);
    symmetric = symmetric && found;
  }
  if (!config.pruned) {
    reps = {{kS, kS}};
  } else {
    for (int l = 0; l < 3; ++l)
      for (int b = 0; b < 3; ++b) {
        const bool opposite = (l == kL && b == kR) || (l == kR && b == kL);
        if (opposite) continue;
        const bool right = l == kR || (l == kS && b == kR);
        if (symmetric && right) continue;
        reps.push_back({l, b});
      }
    for (int l = 0; l < 3; ++l)
      for (int b = 0; b < 3; ++b) {
        int cl = l, cb = b;
        if ((l == kL && b == kR) || (l == kR && b == kL)) cb = kS;
        bool mirrored = false;
        if (symmetric && (cl == kR || (cl == kS && cb == kR))) {
          mirrored = true;
          auto swap = [&](int m) { return m == kL ? kR : m == kR ? kL : m; };
          cl = swap(cl);
          cb = swap(cb);
        }
        int idx = 0;
        while (reps[idx] != std::pair<int, int>{cl, cb}) ++idx;
        state_code_[l * 3 + b] = idx * 2 + (mirrored ? 1 : 0);
      }
  }
  const int states = static_cast<int>(reps.size());
  const size_t per_state = static_cast<size_t>(n_) * n_;
  built_.assign(per_state * states, kUnreached);
  const double pad = c * std::sqrt(0.5);  // the cell's circumradius
  auto centre = [&](int i) { return -e + (i + 0.5) * c; };
  auto cell_of = [&](double v) { return static_cast<int>(std::floor((v + e) * inv_cell_)); };

  std::vector<uint32_t> current, next;
  auto mark = [&](int s, int ix, int iy, int level, std::vector<uint32_t>& list) {
    const size_t idx = static_cast<size_t>(s) * per_state + static_cast<size_t>(iy) * n_ + ix;
    if (built_[idx] > level) {
      built_[idx] = static_cast<uint8_t>(level);
      list.push_back(static_cast<uint32_t>(idx));
    }
  };

  // Level 0: cells touching the footprint (the same for every look-back state).
  const double box0 = reach_ + c;
  const int lo0 = std::max(0, cell_of(-box0)), hi0 = std::min(n_ - 1, cell_of(box0));
  for (int iy = lo0; iy <= hi0; ++iy)
    for (int ix = lo0; ix <= hi0; ++ix)
      if (sensor.Contains({centre(ix), centre(iy)}, pad + kFootprintSlack))
        for (int s = 0; s < states; ++s) mark(s, ix, iy, 0, current);

  // Sensing along a step: level 1 also wherever an allowed first step sweeps the footprint.
  std::vector<uint32_t> level1;
  if (config.rule == SensingRule::kAlong) {
    const double box1 = reach_ + ds_ + c;
    const int lo = std::max(0, cell_of(-box1)), hi = std::min(n_ - 1, cell_of(box1));
    for (int m = 0; m < 3; ++m) {
      std::vector<std::pair<int, int>> swept;
      for (int iy = lo; iy <= hi; ++iy)
        for (int ix = lo; ix <= hi; ++ix)
          if (FirstSensing(Pose{}, ToSegmentKind(mv[m]), ds_, 1.0, sensor,
                           {centre(ix), centre(iy)}, pad + kFootprintSlack))
            swept.push_back({ix, iy});
      for (int s = 0; s < states; ++s)
        if (!config.pruned || g.Allowed(mv[m], mv[reps[s].first], mv[reps[s].second]))
          for (const auto& [ix, iy] : swept) mark(s, ix, iy, 1, level1);
    }
  }

  // Child frames in the parent's body frame: position c_m, heading change theta_m (§3.2.1).
  const double chord = 2.0 * std::sin(config.step_rad / 2.0);
  struct Xf { double cx, cy, cos_t, sin_t; };
  const Xf xf[3] = {
      {chord * std::cos(config.step_rad / 2), chord * std::sin(config.step_rad / 2),
       std::cos(config.step_rad), std::sin(config.step_rad)},
      {chord * std::cos(config.step_rad / 2), -chord * std::sin(config.step_rad / 2),
       std::cos(config.step_rad), -std::sin(config.step_rad)},
      {ds_, 0.0, 1.0, 0.0}};

  for (int level = 1; !current.empty() && level < kUnreached; ++level) {
    next.clear();
    if (level == 1) next.swap(level1);
    for (uint32_t idx : current) {
      const int s_child = static_cast<int>(idx / per_state);
      const size_t rem = idx % per_state;
      const double qx = centre(static_cast<int>(rem % n_)), qy = centre(static_cast<int>(rem / n_));
      for (int m = 0; m < 3; ++m) {
        // Pruned: the child's state fixes the move into it (its last) and the parent's last
        // (its before). Full tree: one state, every move.
        if (config.pruned && m != reps[s_child].first) continue;
        const Xf& t = xf[m];
        const double px = t.cx + t.cos_t * qx - t.sin_t * qy;
        const double py = t.cy + t.sin_t * qx + t.cos_t * qy;
        const int x0 = std::max(0, cell_of(px - pad)), x1 = std::min(n_ - 1, cell_of(px + pad));
        if (x0 > x1) continue;
        for (int b = 0; b < (config.pruned ? 3 : 1); ++b) {
          int s_parent = 0;
          double sy = py;
          if (config.pruned) {
            const int l = reps[s_child].second;
            if ((l == kL && b == kR) || (l == kR && b == kL)) continue;  // never in the tree
            if (!g.Allowed(mv[m], mv[l], mv[b])) continue;
            const int code = state_code_[l * 3 + b];
            s_parent = code >> 1;
            if (code & 1) sy = -py;
          }
          // A stored entry also stands for its mirror image. Pushing the image gives the mirror
          // of these parents, the same stored cells -- except for a parent state that is its
          // own mirror (S, S), which must be marked at both images.
          const bool both = symmetric && config.pruned && reps[s_parent] == std::pair<int, int>{kS, kS};
          for (const double yy : {sy, -sy}) {
            const int y0 = std::max(0, cell_of(yy - pad)), y1 = std::min(n_ - 1, cell_of(yy + pad));
            for (int iy = y0; iy <= y1; ++iy)
              for (int ix = x0; ix <= x1; ++ix) mark(s_parent, ix, iy, level, next);
            if (!both) break;
          }
        }
      }
    }
    if (!next.empty()) max_level_ = level;
    current.swap(next);
  }
  levels_ = built_.data();
  bytes_ = built_.size();
  build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!file.empty()) Save(file, key);
}

std::shared_ptr<const SensingTable> SensingTable::For(const TreeModel& model, double cell,
                                                      double extent) {
  Config config;
  config.step_rad = model.geometry().dpsi();
  config.pruned = model.geometry().pruned();
  config.rule = model.rule();
  config.cell = cell;
  config.extent = extent;
  std::ostringstream key;
  key << "v" << kCodeVersion << ' ' << std::hexfloat << config.step_rad << ' ' << config.pruned
      << ' ' << static_cast<int>(config.rule) << ' ' << cell << ' ' << extent;
  // The footprint to 10 digits: the same footprint scaled into the search frame from another
  // scale differs in its last bits, and must find the same table (the build's 1e-9 slack
  // covers the difference).
  key << std::defaultfloat << std::setprecision(10);
  for (const auto& v : model.scenario().sensor.vertices()) key << ' ' << v.x() << ',' << v.y();
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const SensingTable>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[key.str()];
  if (!slot) {
    std::string file;
    const std::filesystem::path dir = CacheDir();
    std::error_code ec;
    if (!dir.empty() && (std::filesystem::create_directories(dir, ec), std::filesystem::is_directory(dir, ec))) {
      char name[64];
      std::snprintf(name, sizeof name, "sensing_table_%016zx.bin", std::hash<std::string>{}(key.str()));
      file = (dir / name).string();
    }
    slot = std::make_shared<const SensingTable>(config, model.scenario().sensor, file, key.str());
  }
  return slot;
}

}  // namespace sensepath::discrete
