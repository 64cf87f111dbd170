// fcd_bench: the helper behind bench/run.sh (see docs/benchmark.md). Subcommands:
//   mesh IN.obj N OUT.obj [plain]  split every triangle of IN into N×N (midpoint subdivision
//                                  for N = 2), deterministic; writes v, vt, vn (area-weighted),
//                                  or with plain only v and f (as a scan such as the bunny)
//   anim light|heavy|heavy_smooth|heavy_unique|lattice337|lattice16 MESH OUT.json
//                                  the benchmark descriptions, pivot on the object's origin;
//                                  heavy_smooth is heavy with smooth keys (version 2), to
//                                  compare their cost per frame with linear ones; heavy_unique
//                                  gives every key abscissas of its own (no solve is shared)
//   anim space|stack2|stack3 MESH OUT.json
//                                  version 2: light in a tilted space; light then one or two
//                                  more deformers (a stack's later deformers read no tables)
//   eval ANIM MESH FRAMES THREADS [jacobians] [kernel=scalar|sse2|avx2|auto]
//                                  times Deformer::evaluate alone, first pass and steady state
//   tables ANIM MESH THREADS       the key tables' cost: CPU seconds of a pass over frames 1-48
//                                  (every table built) less a steady pass; prints vertices,
//                                  tables, CPU s per table, CPU ns per vertex and table
//   kernels                        the kernel paths this CPU runs (scalar, sse2, avx2)
//   pc2 ANIM MESH FRAMES OUT.pc2   deform and write a PC2 file (stand-in until fcdeform has a
//                                  PC2 writer): float32 xyz, one large write per frame
//   time OUT -- CMD ARGS...        runs CMD, writes "wall_s peak_rss_mb cpu_s" to OUT
// It links the fcdeform library and prints plain numbers for the script to tabulate.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "anim/animation.h"
#include "core/error.h"
#include "deform/deformer.h"
#include "io/format.h"
#include "io/mesh_input.h"
#include "io/number_format.h"

namespace {

using fcd::Vec2;
using fcd::Vec3;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU seconds of this process (all threads): the machine may be shared, wall time then
// overstates what the work costs.
double cpuSeconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

// Resident memory now (MB), to tell what stays from what loading the mesh needed briefly.
double currentRssMb() {
  long pages = 0, resident = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20);
}

double peakRssMb(int who) {
  rusage ru{};
  getrusage(who, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;
}

fcd::Mesh load(const std::string& path) {
  fcd::Diagnostics diag;
  return fcd::loadMesh(path, "", fcd::builtinFormats(), diag);
}

// Points of an N-way split, shared along edges: the n - 1 points inside edge (a, b) are made
// once, from the lower index towards the higher, so both faces see the same doubles.
template <class P>
class EdgeSplitter {
 public:
  EdgeSplitter(std::vector<P>& points, int n) : points_(points), n_(n) {}
  // Index of the point i/n of the way from a to b, 0 < i < n.
  int onEdge(int a, int b, int i) {
    const bool flip = a > b;
    const auto key = flip ? std::pair{b, a} : std::pair{a, b};
    auto it = base_.find(key);
    if (it == base_.end()) {
      const int base = static_cast<int>(points_.size());
      const P lo = points_[key.first], hi = points_[key.second];
      for (int k = 1; k < n_; ++k) points_.push_back(mix(lo, hi, static_cast<double>(k) / n_));
      it = base_.emplace(key, base).first;
    }
    return it->second + (flip ? n_ - i : i) - 1;
  }

  static P mix(const P& a, const P& b, double t);

 private:
  std::vector<P>& points_;
  int n_;
  std::map<std::pair<int, int>, int> base_;
};

template <>
Vec3 EdgeSplitter<Vec3>::mix(const Vec3& a, const Vec3& b, double t) {
  return a + t * (b - a);
}
template <>
Vec2 EdgeSplitter<Vec2>::mix(const Vec2& a, const Vec2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
}

// The lattice point (i, j) of triangle (a, b, c): barycentric ((n-i-j)/n, i/n, j/n).
template <class P>
int latticePoint(EdgeSplitter<P>& split, std::vector<P>& points, const int abc[3], int n, int i,
                 int j) {
  const int k = n - i - j;
  if (i == 0 && j == 0) return abc[0];
  if (i == n) return abc[1];
  if (j == n) return abc[2];
  if (j == 0) return split.onEdge(abc[0], abc[1], i);
  if (i == 0) return split.onEdge(abc[0], abc[2], j);
  if (k == 0) return split.onEdge(abc[1], abc[2], j);
  const double wa = static_cast<double>(k) / n, wb = static_cast<double>(i) / n,
               wc = static_cast<double>(j) / n;
  const P pa = points[abc[0]], pb = points[abc[1]], pc = points[abc[2]];
  if constexpr (std::is_same_v<P, Vec3>)
    points.push_back(Vec3{wa * pa.x + wb * pb.x + wc * pc.x, wa * pa.y + wb * pb.y + wc * pc.y,
                          wa * pa.z + wb * pb.z + wc * pc.z});
  else
    points.push_back(Vec2{wa * pa.x + wb * pb.x + wc * pc.x, wa * pa.y + wb * pb.y + wc * pc.y});
  return static_cast<int>(points.size()) - 1;
}

void appendNum(std::string& out, double v) {
  fcd::appendFixed(out, v, 6);
}

int cmdMesh(const std::string& in, int n, const std::string& out_path, bool plain) {
  const fcd::Mesh m = load(in);
  std::vector<Vec3> pos = m.positions;
  std::vector<Vec2> uv = plain ? std::vector<Vec2>{} : m.texcoords;
  const bool has_uv = !uv.empty();
  EdgeSplitter<Vec3> split_p(pos, n);
  EdgeSplitter<Vec2> split_t(uv, n);
  std::vector<std::array<int, 6>> tris;  // v0 v1 v2 t0 t1 t2
  for (size_t f = 0; f < m.faceCount(); ++f) {
    const uint32_t o = m.face_offsets[f];
    if (m.face_offsets[f + 1] - o != 3) throw std::runtime_error(in + ": not a triangle mesh");
    const int v[3] = {m.corners[o].v, m.corners[o + 1].v, m.corners[o + 2].v};
    const int t[3] = {m.corners[o].vt, m.corners[o + 1].vt, m.corners[o + 2].vt};
    std::vector<int> pv, pt;  // lattice, row j then i
    auto id = [&](int i, int j) { return static_cast<size_t>(j * (n + 1) - j * (j - 1) / 2 + i); };
    pv.resize(id(0, n) + 1);
    pt.resize(pv.size());
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i + j <= n; ++i) {
        pv[id(i, j)] = latticePoint(split_p, pos, v, n, i, j);
        pt[id(i, j)] = has_uv ? latticePoint(split_t, uv, t, n, i, j) : -1;
      }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i + j < n; ++i) {
        const size_t a = id(i, j), b = id(i + 1, j), c = id(i, j + 1);
        tris.push_back({pv[a], pv[b], pv[c], pt[a], pt[b], pt[c]});
        if (i + j < n - 1) {
          const size_t d = id(i + 1, j + 1);
          tris.push_back({pv[b], pv[d], pv[c], pt[b], pt[d], pt[c]});
        }
      }
  }
  // Area-weighted vertex normals, so that the benchmark carries normals as Blender's export does.
  std::vector<Vec3> nrm(pos.size());
  for (const auto& t : tris) {
    const Vec3 c = fcd::cross(pos[t[1]] - pos[t[0]], pos[t[2]] - pos[t[0]]);
    for (int k = 0; k < 3; ++k) nrm[t[k]] = nrm[t[k]] + c;
  }
  std::string s;
  s += "# " + in + " split " + std::to_string(n) + "x" + std::to_string(n) + " by fcd_bench\n";
  for (const Vec3& p : pos) {
    s += "v ";
    appendNum(s, p.x), s += ' ', appendNum(s, p.y), s += ' ', appendNum(s, p.z), s += '\n';
  }
  for (const Vec2& t : uv) {
    s += "vt ";
    appendNum(s, t.x), s += ' ', appendNum(s, t.y), s += '\n';
  }
  if (plain) nrm.clear();
  for (Vec3 q : nrm) {
    const double len = fcd::length(q);
    q = len > 0 ? (1.0 / len) * q : Vec3{0, 0, 1};
    s += "vn ";
    appendNum(s, q.x), s += ' ', appendNum(s, q.y), s += ' ', appendNum(s, q.z), s += '\n';
  }
  for (const auto& t : tris) {
    s += 'f';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      fcd::appendInt(s, t[k] + 1);
      if (plain) continue;
      s += '/';
      if (has_uv) fcd::appendInt(s, t[3 + k] + 1);
      s += '/';
      fcd::appendInt(s, t[k] + 1);
    }
    s += '\n';
  }
  std::ofstream(out_path, std::ios::binary).write(s.data(), static_cast<std::streamsize>(s.size()));
  std::cout << pos.size() << " vertices, " << tris.size() << " triangles\n";
  return 0;
}

std::string num(double v) {
  std::string s;
  fcd::appendShortest(s, v);
  return s;
}

// One key of a linear "values" curve from |a| at w = 0 to |b| at w = 1.
std::string linearKey(int frame, double a, double b) {
  return "{\"frame\": " + std::to_string(frame) + ", \"curve\": {\"degree\": 1, \"values\": [" +
         num(a) + ", " + num(b) + "]}}";
}

// A cubic "points" curve of 6 control points whose abscissas and values vary with the key.
// The abscissas come in three sets, or (|unique|) in a set of their own for every key.
std::string pointsKey(int frame, int key, int channel, double base, double amp, bool unique) {
  std::string s =
      "{\"frame\": " + std::to_string(frame) + ", \"curve\": {\"degree\": 3, \"points\": [";
  for (int i = 0; i < 6; ++i) {
    const double x = -0.05 + 1.1 * i / 5.0 + 0.01 * ((key + i + channel) % 3) +
                     (unique ? 0.0005 * (key + 8 * channel) : 0.0);
    const double y = base + amp * (static_cast<double>(key) / 7.0) *
                                ((i % 2 == 0 ? 1.0 : 0.6) * (i / 5.0) + 0.1 * ((i + channel) % 2));
    s += (i ? ", [" : "[") + num(x) + ", " + num(y) + "]";
  }
  return s + "]}}";
}

// Version 2: the light description's three channels as the first deformer (in a tilted space
// for "space"), then for the stacks a twist about x and a taper about y measuring its input.
int writeStack(const std::string& kind, double px, double py, const std::string& out) {
  const std::string light = "\"channels\": [{\"target\": \"Sx(w)\", \"keys\": [" +
                            linearKey(1, 1, 1) + ", " + linearKey(48, 1, 2) +
                            "]}, {\"target\": \"Sy(w)\", \"keys\": [" + linearKey(1, 1, 1) + ", " +
                            linearKey(48, 1, 2) + "]}, {\"target\": \"Rz(w)\", \"keys\": [" +
                            linearKey(1, 0, 0) + ", " + linearKey(48, 0, 180) + "]}]";
  std::string s = "{\n  \"version\": 2,\n  \"name\": \"fcd_bench " + kind + "\",\n" +
                  "  \"frames\": {\"start\": 1, \"end\": 48, \"fps\": 24},\n  \"deformers\": [\n";
  s += "    {\"pivot\": [" + num(px) + ", " + num(py) + ", 0], " +
       (kind == "space" ? "\"space\": {\"rotation\": [10, -20, 5]}, " : "") + light + "}";
  if (kind != "space")
    s += ",\n    {\"up\": \"x\", \"channels\": [{\"target\": \"Rz(w)\", \"keys\": [" +
         linearKey(1, 0, 0) + ", " + linearKey(48, 0, 90) + "]}]}";
  if (kind == "stack3")
    s += ",\n    {\"up\": \"y\", \"domain\": \"input\", \"channels\": [{\"target\": \"Sx(w)\", "
         "\"keys\": [" +
         linearKey(1, 1, 1) + ", " + linearKey(48, 1, 0.5) + "]}]}";
  s += "\n  ]\n}\n";
  std::ofstream(out) << s;
  return 0;
}

int cmdAnim(const std::string& kind, const std::string& mesh_path, const std::string& out) {
  const fcd::Mesh m = load(mesh_path);
  Vec3 lo = m.positions[0], hi = lo;
  for (const Vec3& p : m.positions)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  // The object's origin (0, 0, 0) in normalised coordinates; Blender's Simple Deform turns and
  // scales about it too (its z measured from an empty at the bottom of the box).
  const double px = (0.0 - lo.x) / (hi.x - lo.x), py = (0.0 - lo.y) / (hi.y - lo.y);
  if (kind == "space" || kind == "stack2" || kind == "stack3") return writeStack(kind, px, py, out);
  // lattice337, lattice16: the light channels moving a Bernstein lattice (issue 15).
  const bool lattice = kind == "lattice337" || kind == "lattice16";
  const bool smooth = kind == "heavy_smooth", unique = kind == "heavy_unique";
  const std::string head =
      !lattice ? "  \"version\": " + std::string(smooth ? "2" : "1") + ",\n"
      : kind == "lattice337"
          ? std::string("  \"version\": 2,\n  \"lattice\": {\"points\": [3, 3, 7]},\n")
          : std::string("  \"version\": 2,\n  \"lattice\": {\"points\": [16, 16, 16]},\n");
  std::string s = "{\n" + head + "  \"name\": \"fcd_bench " + kind + "\",\n" +
                  "  \"frames\": {\"start\": 1, \"end\": 48, \"fps\": 24},\n" + "  \"pivot\": [" +
                  num(px) + ", " + num(py) + ", 0],\n  \"channels\": [\n";
  if (kind == "light" || lattice) {
    s += "    {\"target\": \"Sx(w)\", \"keys\": [" + linearKey(1, 1, 1) + ", " +
         linearKey(48, 1, 2) + "]},\n";
    s += "    {\"target\": \"Sy(w)\", \"keys\": [" + linearKey(1, 1, 1) + ", " +
         linearKey(48, 1, 2) + "]},\n";
    s += "    {\"target\": \"Rz(w)\", \"keys\": [" + linearKey(1, 0, 0) + ", " +
         linearKey(48, 0, 180) + "]}\n";
  } else if (kind == "heavy" || smooth || unique) {
    // Six channels, eight cubic points-curve keys each; one rotation axis, as in the light one.
    const char* targets[6] = {"Sx(w)", "Sy(w)", "Rz(w)", "Tx(w)", "Ty(w)", "Tz(u)"};
    const double base[6] = {1, 1, 0, 0, 0, 0}, amp[6] = {1, 1, 180, 0.1, 0.1, 0.05};
    for (int c = 0; c < 6; ++c) {
      s += "    {\"target\": \"" + std::string(targets[c]) + "\", " +
           (smooth ? "\"interpolation\": \"smooth\", " : "") + "\"keys\": [";
      for (int k = 0; k < 8; ++k)
        s += (k ? ", " : "") + pointsKey(1 + (47 * k) / 7, k, c, base[c], amp[c], unique);
      s += c < 5 ? "]},\n" : "]}\n";
    }
  } else {
    throw std::runtime_error(
        "anim: kind must be light, heavy, heavy_smooth, heavy_unique, lattice337 or lattice16");
  }
  s += "  ]\n}\n";
  std::ofstream(out) << s;
  return 0;
}

int cmdEval(const std::string& anim_path, const std::string& mesh_path, int frames, int threads,
            bool jacobians, fcd::KernelPath kernel) {
  const fcd::Animation anim = fcd::loadAnimation(anim_path);
  const fcd::Mesh m = load(mesh_path);
  fcd::Diagnostics diag;
  // A budget large enough to keep every table, so that the second pass is the steady state.
  const fcd::Deformer deformer(anim, m.positions,
                               {.jacobians = jacobians,
                                .table_budget = size_t{2} << 30,
                                .threads = threads,
                                .kernel = kernel},
                               diag);
  std::vector<Vec3> pos(m.positions.size());
  std::vector<fcd::Mat3> jac(jacobians ? m.positions.size() : 0);
  const auto frameAt = [&](int i) { return 1 + (frames > 1 ? (47.0 * i) / (frames - 1) : 0.0); };
  auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) deformer.evaluate(frameAt(i), pos, jac);
  const double first = since(t0);
  t0 = Clock::now();
  const double cpu0 = cpuSeconds();
  int passes = 0;
  do {  // repeat to at least a second so that small meshes time well
    for (int i = 0; i < frames; ++i) deformer.evaluate(frameAt(i), pos, jac);
    ++passes;
  } while (since(t0) < 1.0);
  const double steady = since(t0) / (passes * frames);
  const double steady_cpu = (cpuSeconds() - cpu0) / (passes * frames);
  // vertices, first-pass s/frame, steady s/frame (wall), steady CPU s/frame, tables, peak MB,
  // resident MB at the end (mesh, deformer, its tables and the output arrays)
  std::printf("%zu %.6f %.9f %.9f %zu %.1f %.1f\n", m.positions.size(), first / frames, steady,
              steady_cpu, deformer.tablesBuilt(), peakRssMb(RUSAGE_SELF), currentRssMb());
  return 0;
}

int cmdTables(const std::string& anim_path, const std::string& mesh_path, int threads) {
  const fcd::Animation anim = fcd::loadAnimation(anim_path);
  const fcd::Mesh m = load(mesh_path);
  fcd::Diagnostics diag;
  const fcd::Deformer deformer(anim, m.positions,
                               {.table_budget = size_t{2} << 30, .threads = threads}, diag);
  std::vector<Vec3> pos(m.positions.size());
  const auto pass = [&] {
    const double cpu0 = cpuSeconds();
    for (int f = 1; f <= 48; ++f) deformer.evaluate(f, pos, {});
    return cpuSeconds() - cpu0;
  };
  const double first = pass();
  double steady = pass();
  for (int i = 0; i < 2; ++i) steady = std::min(steady, pass());
  const std::size_t tables = deformer.tablesBuilt();
  const double per_table = tables ? (first - steady) / static_cast<double>(tables) : 0.0;
  std::printf("%zu %zu %.6f %.3f\n", m.positions.size(), tables, per_table,
              per_table * 1e9 / static_cast<double>(std::max<std::size_t>(1, m.positions.size())));
  return 0;
}

void put32(std::string& s, const void* p) {
  s.append(static_cast<const char*>(p), 4);
}

int cmdPc2(const std::string& anim_path, const std::string& mesh_path, int frames,
           const std::string& out) {
  const fcd::Animation anim = fcd::loadAnimation(anim_path);
  fcd::Mesh m = load(mesh_path);
  m = fcd::withoutNormals(m);
  fcd::Diagnostics diag;
  const fcd::Deformer deformer(anim, m.positions, {}, diag);
  std::vector<Vec3> pos(m.positions.size());
  std::string buf = "POINTCACHE2";
  buf += '\0';
  const int32_t version = 1, points = static_cast<int32_t>(pos.size()), count = frames;
  const float start = 1, rate = 1;
  put32(buf, &version), put32(buf, &points), put32(buf, &start), put32(buf, &rate),
      put32(buf, &count);
  FILE* f = std::fopen(out.c_str(), "wb");
  if (!f) throw std::runtime_error(out + ": cannot create");
  std::fwrite(buf.data(), 1, buf.size(), f);
  std::vector<float> xyz(pos.size() * 3);
  for (int i = 0; i < frames; ++i) {
    deformer.evaluate(1 + i, pos, {});
    for (size_t k = 0; k < pos.size(); ++k) {
      xyz[3 * k] = static_cast<float>(pos[k].x);
      xyz[3 * k + 1] = static_cast<float>(pos[k].y);
      xyz[3 * k + 2] = static_cast<float>(pos[k].z);
    }
    if (std::fwrite(xyz.data(), sizeof(float), xyz.size(), f) != xyz.size())
      throw std::runtime_error(out + ": write failed");
  }
  if (std::fclose(f) != 0) throw std::runtime_error(out + ": write failed");
  return 0;
}

int cmdTime(const std::string& out, char** argv) {
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    execvp(argv[0], argv);
    std::perror(argv[0]);
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  const double wall = since(t0);
  const double cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                     1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  std::ofstream(out) << wall << ' ' << static_cast<double>(ru.ru_maxrss) / 1024.0 << ' ' << cpu
                     << '\n';
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if ((a.size() == 4 || (a.size() == 5 && a[4] == "plain")) && a[0] == "mesh")
      return cmdMesh(a[1], std::stoi(a[2]), a[3], a.size() == 5);
    if (a.size() == 4 && a[0] == "anim") return cmdAnim(a[1], a[2], a[3]);
    if (a.size() >= 5 && a.size() <= 7 && a[0] == "eval") {
      bool jacobians = false;
      fcd::KernelPath kernel = fcd::KernelPath::automatic;
      for (std::size_t i = 5; i < a.size(); ++i) {
        if (a[i].rfind("kernel=", 0) == 0)
          kernel = fcd::parseKernelName(a[i].substr(7));
        else
          jacobians = true;
      }
      return cmdEval(a[1], a[2], std::stoi(a[3]), std::stoi(a[4]), jacobians, kernel);
    }
    if (a.size() == 4 && a[0] == "tables") return cmdTables(a[1], a[2], std::stoi(a[3]));
    if (a.size() == 1 && a[0] == "kernels") {
      // The kernel paths this CPU runs, for bench/run.sh to time each.
      for (fcd::KernelPath p :
           {fcd::KernelPath::scalar, fcd::KernelPath::sse2, fcd::KernelPath::avx2})
        if (fcd::kernelAvailable(p)) std::printf("%s\n", fcd::kernelName(p));
      return 0;
    }
    if (a.size() == 5 && a[0] == "pc2") return cmdPc2(a[1], a[2], std::stoi(a[3]), a[4]);
    if (a.size() >= 4 && a[0] == "time" && a[2] == "--") return cmdTime(a[1], argv + 4);
  } catch (const std::exception& e) {
    std::cerr << "fcd_bench: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: see the comment at the top of bench/fcd_bench.cpp\n";
  return 2;
}
