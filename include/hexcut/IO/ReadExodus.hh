#pragma once
/// \file ReadExodus.hh
/// Exodus II reader (.exo, .e), on the netCDF C library (classic CDF-1/2/5 and netCDF-4/HDF5).
/// Built only with HEXCUT_WITH_EXODUS (target hexcut::exodus); without it read_exodus() throws
/// an IoError saying so. The mapping is the writer's (Exodus.hh).
///
/// The file is read through netCDF directly, not through the Exodus library: its read calls
/// size their copies from dimensions that the file may contradict (a dimension of 2^32 + 5
/// stored into an int), print on their own, and allocate whatever a dimension says. Here
/// every read names its exact shape, and before anything is allocated:
///  - a classic file's header is walked (every count bounded by the bytes left, every
///    fixed-size variable and the last record inside the file);
///  - every dimension used as a count is at most INT_MAX (hexcut indexes with int);
///  - the bytes of every variable read are charged to the file's size: unfiltered data lies in
///    the file, so all of it together is at most the file's size; compressed netCDF-4 data at
///    most 1032 times that (deflate's limit). A netCDF-4 file that declares more (HDF5 reads
///    chunks never written as fill values) is refused as declaring more than it holds.
/// So memory stays in proportion to the file, and every refusal is one IoError naming the file.
///
/// The HDF5 library under netCDF-4 crashes on some malformed files (a free of a bad pointer
/// while it lists a group's links, found by fuzz_exodus), which no check before it can rule
/// out, and which may corrupt the heap without a signal. So a netCDF-4 file is read in a child
/// process (fork) that passes the mesh, or its one-line refusal, back through a pipe: killed by
/// a signal, or not done within a time in proportion to the file, the file is refused, and the
/// calling process never runs HDF5 on it. (HDF5 sizes its own chunk buffers from the chunk
/// index, which a corrupt file may make huge: that memory is the child's, outside the budget
/// above; under a memory limit the allocation fails and the read is refused as an HDF error.)
#include <hexcut/IO/IOCommon.hh>
#include <hexcut/IO/MeshData.hh>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>
#include <cctype>
#include <fcntl.h>
#include <new>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(HEXCUT_WITH_EXODUS)
#include <netcdf.h>
#include <netcdf_filter.h>
#endif
// Under ASan or UBSan a child's report would run the parent's death callbacks (libFuzzer's
// writes a crash file): the child sets its own.
#if defined(__SANITIZE_ADDRESS__)
#define HEXCUT_SANITIZED_CHILD 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(undefined_behavior_sanitizer)
#define HEXCUT_SANITIZED_CHILD 1
#endif
#endif
#if defined(HEXCUT_SANITIZED_CHILD)
#include <sanitizer/common_interface_defs.h>
#endif

namespace hexcut {
namespace detail {

/// Exodus side number (1-based) of each MeshData hex side S1..S6 (hex_side_nodes()).
/// Exodus HEX8 sides: 1 = nodes 0154, 2 = 1265, 3 = 2376, 4 = 0473, 5 = 0321, 6 = 4567.
inline const std::array<int, 6>& exodus_side_of_abaqus() {
  static const std::array<int, 6> s = {5, 6, 1, 2, 3, 4};
  return s;
}

/// _a * _b, saturated at UINT64_MAX (sizes declared by a file may overflow).
inline std::uint64_t saturating_mul(std::uint64_t _a, std::uint64_t _b) {
  if (_a != 0 && _b > std::numeric_limits<std::uint64_t>::max() / _a) return std::numeric_limits<std::uint64_t>::max();
  return _a * _b;
}
inline std::uint64_t saturating_add(std::uint64_t _a, std::uint64_t _b) {
  return _b > std::numeric_limits<std::uint64_t>::max() - _a ? std::numeric_limits<std::uint64_t>::max() : _a + _b;
}

/// What a file starts with, as far as the Exodus reader cares.
enum class NetcdfKind { Classic, Hdf5, Other };
inline NetcdfKind netcdf_kind(const std::string& _head) {
  if (_head.size() >= 4 && _head.compare(0, 3, "CDF") == 0 && (_head[3] == 1 || _head[3] == 2 || _head[3] == 5))
    return NetcdfKind::Classic;
  if (_head.size() >= 8 && _head.compare(0, 8, "\x89HDF\r\n\x1a\n") == 0) return NetcdfKind::Hdf5;
  return NetcdfKind::Other;
}

/// Walks the header of a classic netCDF file (CDF-1, -2, -5: magic, record count, dimensions,
/// global attributes, then each variable's name, shape, attributes, type, size and offset)
/// before the library reads it. Throws IoError when a count cannot fit in the bytes left, a
/// variable names a dimension that is not there, or the data the header declares lies past
/// the file's end: the library opens a classic file cut short and reads its missing data as
/// fill values. (Unpadded at the end: the format may leave the last padding off.)
class ClassicHeaderCheck {
public:
  ClassicHeaderCheck(const std::string& _path, std::uint64_t _size) : path_(_path), size_(_size) {}

  void run() {
    f_ = std::fopen(path_.c_str(), "rb");
    if (!f_) throw IoError(path_, "open", std::string("cannot open file: ") + std::strerror(errno));
    struct Close { std::FILE* f; ~Close() { std::fclose(f); } } close_f{f_};
    skip(3);
    version_ = int(get(1));
    nb_ = version_ == 5 ? 8 : 4;
    const std::uint64_t numrecs = get(nb_);
    const bool streaming = numrecs == (version_ == 5 ? ~0ULL : 0xFFFFFFFFULL);
    dimensions();
    attributes("global attribute");
    variables();
    if (streaming) return;  // no record count: nothing to compare the records with
    std::uint64_t need = fixed_end_;
    if (rec_last_ != ~0ULL && numrecs > 0)
      need = std::max(need, saturating_add(saturating_add(rec_last_, saturating_mul(numrecs - 1, rec_size_)), rec_last_bytes_));
    if (size_ < need)
      throw IoError(path_, "byte " + std::to_string(size_), "truncated: the header declares " + std::to_string(need) + " bytes");
  }

private:
  [[noreturn]] void fail(const std::string& _why) const {
    throw IoError(path_, "header byte " + std::to_string(pos_), "bad netCDF header: " + _why);
  }
  std::uint64_t left() const { return size_ > pos_ ? size_ - pos_ : 0; }
  std::uint64_t get(int _n) {  // big-endian unsigned of _n bytes
    std::uint64_t v = 0;
    for (int i = 0; i < _n; ++i) {
      const int c = std::fgetc(f_);
      if (c == EOF) fail("the file ends inside its header");
      v = (v << 8) | unsigned(c);
    }
    pos_ += std::uint64_t(_n);
    return v;
  }
  void skip(std::uint64_t _n) {
    if (_n > left() || std::fseek(f_, long(_n), SEEK_CUR) != 0) fail("the file ends inside its header");
    pos_ += _n;
  }
  /// A list count: each item takes at least `_min_bytes` of what is left.
  std::uint64_t count(std::uint64_t _n, std::uint64_t _min_bytes, const char* _what) const {
    if (saturating_mul(_n, _min_bytes) > left())
      fail(std::string(_what) + " count " + std::to_string(_n) + " cannot fit in the " + std::to_string(left()) + " bytes left");
    return _n;
  }
  /// A list header: absent (two zeros) or `_tag` and a count.
  std::uint64_t list(std::uint64_t _tag, std::uint64_t _min_item, const char* _what) {
    const std::uint64_t tag = get(4), n = get(nb_);
    if (tag == 0 && n == 0) return 0;
    if (tag != _tag) fail(std::string("expected the ") + _what + " list");
    return count(n, _min_item, _what);
  }
  void name() {
    const std::uint64_t n = get(nb_);
    if (n == 0 || n > 100000) fail("a name of " + std::to_string(n) + " characters");
    skip((n + 3) / 4 * 4);
  }
  static std::uint64_t type_size(std::uint64_t _t) {
    switch (_t) {
      case 1: case 2: case 7: return 1;      // byte, char, ubyte
      case 3: case 8: return 2;              // short, ushort
      case 4: case 5: case 9: return 4;      // int, float, uint
      case 6: case 10: case 11: return 8;    // double, int64, uint64
      default: return 0;
    }
  }
  void dimensions() {
    const std::uint64_t n = list(0x0A, 4 + 4 + std::uint64_t(nb_), "dimension");
    for (std::uint64_t i = 0; i < n; ++i) {
      name();
      dim_len_.push_back(get(nb_));
    }
  }
  void attributes(const char* _what) {
    const std::uint64_t n = list(0x0C, 4 + 4 + 4 + std::uint64_t(nb_), _what);
    for (std::uint64_t i = 0; i < n; ++i) {
      name();
      const std::uint64_t t = type_size(get(4));
      if (t == 0) fail(std::string("unknown type of a ") + _what);
      const std::uint64_t cnt = get(nb_);
      skip((saturating_mul(t, cnt) + 3) / 4 * 4);
    }
  }
  void variables() {
    const int off = version_ == 1 ? 4 : 8;
    const std::uint64_t n = list(0x0B, 4 + 4 + std::uint64_t(3 * nb_ + 4 + off), "variable");
    for (std::uint64_t i = 0; i < n; ++i) {
      name();
      const std::uint64_t nd = count(get(nb_), std::uint64_t(nb_), "dimension id");
      bool rec = false;
      std::uint64_t values = 1;  // per record for a record variable
      for (std::uint64_t d = 0; d < nd; ++d) {
        const std::uint64_t id = get(nb_);
        if (id >= dim_len_.size()) fail("a variable names dimension " + std::to_string(id) + " of " + std::to_string(dim_len_.size()));
        if (d == 0 && dim_len_[id] == 0) rec = true;
        else values = saturating_mul(values, dim_len_[id]);
      }
      attributes("variable attribute");
      const std::uint64_t t = type_size(get(4));
      if (t == 0) fail("unknown type of a variable");
      const std::uint64_t vsize = get(nb_), begin = get(off);
      const std::uint64_t bytes = saturating_mul(t, values);
      if (rec) {
        rec_size_ = saturating_add(rec_size_, vsize);
        if (rec_last_ == ~0ULL || begin > rec_last_) { rec_last_ = begin; rec_last_bytes_ = bytes; }
      } else {
        fixed_end_ = std::max(fixed_end_, saturating_add(begin, bytes));
      }
    }
  }

  const std::string& path_;
  std::uint64_t size_, pos_ = 0;
  std::FILE* f_ = nullptr;
  int version_ = 1, nb_ = 4;
  std::vector<std::uint64_t> dim_len_;
  std::uint64_t fixed_end_ = 0, rec_size_ = 0, rec_last_ = ~0ULL, rec_last_bytes_ = 0;
};

/// MeshData to bytes and back, to pass a mesh from a child process to its parent (both the
/// same program: native sizes and byte order). Unpacking checks every count against the bytes
/// left and every index against what it indexes, as a reader does.
class MeshDataWire {
public:
  static std::string pack(const MeshData& _m) {
    std::string o;
    put(o, _m.points.size());
    o.append(reinterpret_cast<const char*>(_m.points.data()), _m.points.size() * sizeof(Vec3));
    put(o, _m.hexes.size());
    o.append(reinterpret_cast<const char*>(_m.hexes.data()), _m.hexes.size() * sizeof(std::array<int, 8>));
    for (const auto* arrays : {&_m.point_data, &_m.cell_data}) {
      put(o, arrays->size());
      for (const DataArray& a : *arrays) {
        text(o, a.name);
        put(o, std::uint64_t(a.n_components));
        put(o, std::uint64_t(a.integral));
        put(o, a.values.size());
        o.append(reinterpret_cast<const char*>(a.values.data()), a.values.size() * sizeof(double));
      }
    }
    put(o, _m.group_names.size());
    for (const GroupName& g : _m.group_names) { put(o, std::uint64_t(std::int64_t(g.dim))); put(o, std::uint64_t(std::int64_t(g.tag))); text(o, g.name); }
    auto ints = [&](const std::string& _name, const std::vector<int>& _v) {
      text(o, _name);
      put(o, _v.size());
      o.append(reinterpret_cast<const char*>(_v.data()), _v.size() * sizeof(int));
    };
    put(o, _m.node_sets.size());
    for (const NodeSet& n : _m.node_sets) ints(n.name, n.nodes);
    put(o, _m.element_sets.size());
    for (const ElementSet& e : _m.element_sets) ints(e.name, e.cells);
    put(o, _m.side_sets.size());
    for (const SideSet& ss : _m.side_sets) {
      text(o, ss.name);
      put(o, ss.sides.size());
      o.append(reinterpret_cast<const char*>(ss.sides.data()), ss.sides.size() * sizeof(std::array<int, 2>));
    }
    text(o, _m.element_type);
    return o;
  }

  static MeshData unpack(const std::string& _path, const std::string& _b) {
    Reader r{_path, _b};
    MeshData m;
    r.array(m.points, r.count(sizeof(Vec3)));
    r.array(m.hexes, r.count(sizeof(std::array<int, 8>)));
    for (auto* arrays : {&m.point_data, &m.cell_data}) {
      arrays->resize(r.count(24));
      for (DataArray& a : *arrays) {
        a.name = r.text();
        a.n_components = int(std::min<std::uint64_t>(r.get(), 1000));
        a.integral = r.get() != 0;
        r.array(a.values, r.count(sizeof(double)));
      }
    }
    m.group_names.resize(r.count(24));
    for (GroupName& g : m.group_names) { g.dim = int(std::int64_t(r.get())); g.tag = int(std::int64_t(r.get())); g.name = r.text(); }
    m.node_sets.resize(r.count(16));
    for (NodeSet& n : m.node_sets) { n.name = r.text(); r.array(n.nodes, r.count(sizeof(int))); }
    m.element_sets.resize(r.count(16));
    for (ElementSet& e : m.element_sets) { e.name = r.text(); r.array(e.cells, r.count(sizeof(int))); }
    m.side_sets.resize(r.count(16));
    for (SideSet& ss : m.side_sets) { ss.name = r.text(); r.array(ss.sides, r.count(sizeof(std::array<int, 2>))); }
    m.element_type = r.text();
    check_hexes(_path, m, [](std::size_t c) { return "element " + std::to_string(c + 1); });
    // (arrays and sets: check_for_write() checks them before any writer indexes with them)
    return m;
  }

private:
  static void put(std::string& _o, std::uint64_t _v) { _o.append(reinterpret_cast<const char*>(&_v), sizeof _v); }
  static void text(std::string& _o, const std::string& _s) { put(_o, _s.size()); _o += _s; }
  struct Reader {
    const std::string& path;
    const std::string& b;
    std::size_t at = 0;
    [[noreturn]] void fail() const { throw IoError(path, "open", "the child process that read the file sent a malformed mesh"); }
    std::uint64_t get() {
      std::uint64_t v;
      if (b.size() - at < sizeof v) fail();
      std::memcpy(&v, b.data() + at, sizeof v);
      at += sizeof v;
      return v;
    }
    std::size_t count(std::size_t _each) {
      const std::uint64_t n = get();
      if (n > (b.size() - at) / _each) fail();
      return std::size_t(n);
    }
    std::string text() {
      const std::size_t n = count(1);
      std::string s = b.substr(at, n);
      at += n;
      return s;
    }
    template <class T>
    void array(std::vector<T>& _v, std::size_t _n) {
      _v.resize(_n);
      if (_n > 0) std::memcpy(static_cast<void*>(_v.data()), b.data() + at, _n * sizeof(T));
      at += _n * sizeof(T);
    }
  };
};

/// `_read()` (which returns a MeshData) run in a child process, its mesh or its IoError passed
/// back through a pipe (see the file comment): the parent never runs it. Killed by a signal,
/// or not done within `_seconds`, the file is refused. Without a child (fork fails) it runs here.
template <class Read>
MeshData read_in_child(const std::string& _path, double _seconds, Read&& _read) {
  int fds[2];
  if (::pipe(fds) != 0) return _read();
  std::fflush(nullptr);  // the child exits without flushing: nothing of ours is written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return _read();
  }
  if (pid == 0) {
    ::close(fds[0]);
    // the parent's handlers are not the child's: a crash or a signal just ends it, and what
    // the C libraries print then ("free(): invalid pointer") is nobody's line
    for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGINT, SIGTERM, SIGHUP}) std::signal(sig, SIG_DFL);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) { ::dup2(null, 1); ::dup2(null, 2); ::close(null); }
#if defined(HEXCUT_SANITIZED_CHILD)
    __sanitizer_set_death_callback([] { ::_exit(134); });  // a sanitizer's report ends the child, not the fuzzer
#endif
    std::string out;
    try {
      out = "M" + MeshDataWire::pack(_read());
    } catch (const IoError& e) {
      out = "E" + std::string(1, char(std::min<std::size_t>(e.where().size(), 255))) + e.where().substr(0, 255) + e.reason();
    } catch (const std::bad_alloc&) {
      out = "A";
    } catch (const std::exception& e) {
      out = std::string("X") + e.what();
    }
    for (std::size_t done = 0; done < out.size();) {
      const ssize_t w = ::write(fds[1], out.data() + done, out.size() - done);
      if (w <= 0 && errno != EINTR) break;
      if (w > 0) done += std::size_t(w);
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string in;
  const auto t0 = std::chrono::steady_clock::now();
  bool timed_out = false;
  for (char buf[1 << 16];;) {
    const double left = _seconds - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) { timed_out = true; break; }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, int(std::min(left, 1.0) * 1000) + 1);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    in.append(buf, std::size_t(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
  if (timed_out)
    throw IoError(_path, "open", "corrupt netCDF-4 (HDF5) file: the HDF5 library did not finish reading it in " +
                                     std::to_string(int(_seconds)) + " s");
  if (WIFSIGNALED(status) || in.empty())
    throw IoError(_path, "open", "corrupt netCDF-4 (HDF5) file: the HDF5 library crashed reading it" +
                                     (WIFSIGNALED(status) ? " (signal " + std::to_string(WTERMSIG(status)) + ")" : std::string()));
  switch (in[0]) {
    case 'M': return MeshDataWire::unpack(_path, in.substr(1));
    case 'E': {
      const std::size_t n = in.size() > 1 ? std::size_t(static_cast<unsigned char>(in[1])) : 0;
      if (in.size() < 2 + n) break;
      throw IoError(_path, in.substr(2, n), in.substr(2 + n));
    }
    case 'A': throw std::bad_alloc();
    case 'X': throw Error(in.substr(1));
  }
  throw IoError(_path, "open", "the child process that read the file sent a malformed answer");
}

#if defined(HEXCUT_WITH_EXODUS)
/// An Exodus II file read through netCDF: every dimension bounded, every read of an exact
/// shape, every byte charged to the file's size (see the file comment).
class ExodusReader {
public:
  explicit ExodusReader(const std::string& _path) : path_(_path) {}
  ~ExodusReader() { if (id_ >= 0) nc_close(id_); }
  ExodusReader(const ExodusReader&) = delete;
  ExodusReader& operator=(const ExodusReader&) = delete;

  /// The mesh; a netCDF-4 file is read by a child process (read_in_child).
  MeshData run() {
    if (!hdf5_file()) return read();
    // ample for any file the byte budget lets through (at most 1032 times the file's bytes of
    // compressed data are read)
    std::error_code ec;
    const double seconds = 30.0 + double(std::filesystem::file_size(path_, ec)) / 1.0e6;
    return read_in_child(path_, seconds, [&] { return ExodusReader(path_).read(); });
  }

private:
  /// Whether the file starts as HDF5 (netCDF-4) does.
  bool hdf5_file() const {
    std::string head(8, '\0');
    std::FILE* f = std::fopen(path_.c_str(), "rb");
    if (!f) return false;
    head.resize(std::fread(&head[0], 1, head.size(), f));
    std::fclose(f);
    return netcdf_kind(head) == NetcdfKind::Hdf5;
  }

  MeshData read() {
    open();
    if (dim("num_dim") != 3) fail("header", std::to_string(dim("num_dim")) + "-D mesh; only 3-D hex meshes are read");
    nn_ = dim("num_nodes", false);
    ne_ = dim("num_elem", false);
    read_points();
    read_blocks();
    restore_cell_order();
    read_node_sets();
    read_element_sets();
    read_side_sets();
    read_variables();
    for (auto& a : m_.point_data) a.integral = all_integers(a.values, 9.0e15);
    for (auto& a : m_.cell_data) a.integral = all_integers(a.values, 9.0e15);
    check_hexes(path_, m_, [](std::size_t c) { return "element " + std::to_string(c + 1); });
    return std::move(m_);
  }

  /// deflate cannot shrink data more than this: the most compressed data a file can hold
  static constexpr std::uint64_t max_inflation = 1032;
  /// In a wanted shape: any length; in a read's extent: the whole dimension.
  static constexpr std::size_t any = std::numeric_limits<std::size_t>::max();

  [[noreturn]] void fail(const std::string& _where, const std::string& _why) const { throw IoError(path_, _where, _why); }
  void check(int _rc, const std::string& _where) const {
    if (_rc != NC_NOERR) fail(_where, std::string("netCDF: ") + nc_strerror(_rc));
  }

  void open() {
    namespace fs = std::filesystem;
    std::error_code ec;
    const auto st = fs::status(path_, ec);
    if (ec || !fs::exists(st)) fail("open", "cannot open file: no such file");
    if (!fs::is_regular_file(st)) fail("open", "cannot open file: not a regular file");
    size_ = fs::file_size(path_, ec);
    if (ec) fail("open", "cannot open file: " + ec.message());
    std::string head(8, '\0');
    if (std::FILE* f = std::fopen(path_.c_str(), "rb")) {
      head.resize(std::fread(&head[0], 1, head.size(), f));
      std::fclose(f);
    } else {
      fail("open", std::string("cannot open file: ") + std::strerror(errno));
    }
    const NetcdfKind kind = netcdf_kind(head);
    if (head.empty()) fail("open", "empty file");
    if (kind == NetcdfKind::Other)
      fail("open", head.size() < 8 && head.compare(0, head.size(), std::string("\x89HDF\r\n\x1a\n", head.size())) == 0
                       ? "truncated netCDF-4 (HDF5) file"
                       : "not an Exodus II file (neither netCDF classic nor netCDF-4/HDF5)");
    if (kind == NetcdfKind::Classic) ClassicHeaderCheck(path_, size_).run();
    nc4_ = kind == NetcdfKind::Hdf5;
    const int rc = nc_open(path_.c_str(), NC_NOWRITE, &id_);
    if (rc != NC_NOERR) {
      id_ = -1;
      fail("open", std::string("not a readable Exodus II file (netCDF: ") + nc_strerror(rc) + ")");
    }
    index_variables();
  }

  /// Every variable's id by name, once: the per-block and per-variable lookups below go
  /// through this map, so their number is the file's, not a product of two counts it declares.
  void index_variables() {
    int nv = 0;
    check(nc_inq_nvars(id_, &nv), "header");
    for (int v = 0; v < nv; ++v) {
      char name[NC_MAX_NAME + 1] = {0};
      check(nc_inq_varname(id_, v, name), "header");
      var_[name] = v;
    }
  }
  int var(const std::string& _name) const {
    auto it = var_.find(_name);
    return it == var_.end() ? -1 : it->second;
  }

  /// Dimension `_name`'s length, at most INT_MAX; an absent one is 0 unless `_required`.
  std::size_t dim(const std::string& _name, bool _required = true) const {
    int d = -1;
    if (nc_inq_dimid(id_, _name.c_str(), &d) != NC_NOERR) {
      if (_required) fail("header", "no dimension " + _name);
      return 0;
    }
    std::size_t n = 0;
    check(nc_inq_dimlen(id_, d, &n), "dimension " + _name);
    if (n > std::size_t(std::numeric_limits<int>::max()))
      fail("dimension " + _name, std::to_string(n) + " is too large (hexcut indexes with int)");
    return n;
  }

  /// The shape of variable `_v`, checked to be `_want` (`any` in `_want`: any length there).
  std::vector<std::size_t> shape(int _v, const std::string& _name, std::vector<std::size_t> _want) const {
    int nd = 0;
    check(nc_inq_varndims(id_, _v, &nd), "variable " + _name);
    if (nd != int(_want.size()))
      fail("variable " + _name, std::to_string(nd) + " dimensions, expected " + std::to_string(_want.size()));
    std::vector<int> dims(std::size_t(nd), 0);
    if (nd > 0) check(nc_inq_vardimid(id_, _v, dims.data()), "variable " + _name);
    std::vector<std::size_t> len(std::size_t(nd), 0);
    for (int k = 0; k < nd; ++k) {
      check(nc_inq_dimlen(id_, dims[std::size_t(k)], &len[std::size_t(k)]), "variable " + _name);
      if (_want[std::size_t(k)] != any && len[std::size_t(k)] != _want[std::size_t(k)])
        fail("variable " + _name, "dimension " + std::to_string(k + 1) + " is " + std::to_string(len[std::size_t(k)]) +
                                      ", expected " + std::to_string(_want[std::size_t(k)]));
    }
    return len;
  }

  /// Charges the read of `_n` values of variable `_v` to the file's size, before anything is
  /// allocated for them.
  void charge(int _v, const std::string& _name, std::uint64_t _n) {
    nc_type t = 0;
    std::size_t w = 0;
    check(nc_inq_vartype(id_, _v, &t), "variable " + _name);
    check(nc_inq_type(id_, t, nullptr, &w), "variable " + _name);
    std::size_t nfilters = 0;
    const bool filtered = nc4_ && nc_inq_var_filter_ids(id_, _v, &nfilters, nullptr) == NC_NOERR && nfilters > 0;
    const std::uint64_t bytes = saturating_mul(_n, std::max<std::size_t>(w, 1));
    std::uint64_t& sum = filtered ? packed_ : plain_;
    const std::uint64_t limit = filtered ? saturating_mul(size_, max_inflation) : size_;
    sum = saturating_add(sum, bytes);
    if (sum > limit)
      fail("variable " + _name, std::to_string(bytes) + " bytes of data (" + std::to_string(_n) + " values), more than the file's " +
                                    std::to_string(size_) + " bytes can hold");
  }

  /// The values of variable `_name` in the box at `_start` of extent `_count` (whole
  /// dimensions where `_count` says `any`), converted by netCDF to T.
  template <class T>
  std::vector<T> slab(const std::string& _name, std::vector<std::size_t> _start, std::vector<std::size_t> _count,
                      const std::vector<std::size_t>& _want) {
    const int v = var(_name);
    if (v < 0) fail("variable " + _name, "missing");
    const std::vector<std::size_t> len = shape(v, _name, _want);
    std::uint64_t n = 1;
    for (std::size_t k = 0; k < len.size(); ++k) {
      if (_count[k] == any) _count[k] = len[k];
      if (_start[k] > len[k] || _count[k] > len[k] - _start[k])
        fail("variable " + _name, "reads past its dimension " + std::to_string(k + 1));
      n = saturating_mul(n, _count[k]);
    }
    charge(v, _name, n);
    std::vector<T> out(static_cast<std::size_t>(n));
    if (n == 0) return out;
    int rc;
    if constexpr (std::is_same_v<T, double>) rc = nc_get_vara_double(id_, v, _start.data(), _count.data(), out.data());
    else if constexpr (std::is_same_v<T, long long>) rc = nc_get_vara_longlong(id_, v, _start.data(), _count.data(), out.data());
    else rc = nc_get_vara_text(id_, v, _start.data(), _count.data(), out.data());
    check(rc, "variable " + _name);
    return out;
  }
  /// A whole variable of exactly shape `_want`.
  template <class T>
  std::vector<T> whole(const std::string& _name, const std::vector<std::size_t>& _want) {
    return slab<T>(_name, std::vector<std::size_t>(_want.size(), 0), _want, _want);
  }
  /// Integers that must fit an int (ids, node numbers, sides).
  std::vector<int> ints(const std::string& _name, const std::vector<std::size_t>& _want) {
    const std::vector<long long> a = whole<long long>(_name, _want);
    std::vector<int> out(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a[i] < std::numeric_limits<int>::min() || a[i] > std::numeric_limits<int>::max())
        fail("variable " + _name, "value " + std::to_string(a[i]) + " does not fit an int");
      out[i] = int(a[i]);
    }
    return out;
  }
  /// `_n` names from the character variable `_name` (n x len), empty when it is absent.
  std::vector<std::string> names(const std::string& _name, std::size_t _n) {
    std::vector<std::string> out(_n);
    const int v = var(_name);
    nc_type t = 0;
    if (v < 0 || _n == 0 || nc_inq_vartype(id_, v, &t) != NC_NOERR || t != NC_CHAR) return out;
    const std::vector<std::size_t> len = shape(v, _name, {_n, any});
    const std::vector<char> text = whole<char>(_name, {_n, len[1]});
    for (std::size_t i = 0; i < _n; ++i) {
      const char* row = text.data() + i * len[1];
      out[i].assign(row, strnlen(row, len[1]));
    }
    return out;
  }
  /// Text attribute `_att` of variable `_name` ("" when absent), at most 256 characters.
  std::string text_attribute(const std::string& _name, const char* _att) const {
    const int v = var(_name);
    nc_type t = 0;
    std::size_t len = 0;
    if (v < 0 || nc_inq_att(id_, v, _att, &t, &len) != NC_NOERR || t != NC_CHAR || len > 256) return "";
    std::string s(len, '\0');
    if (len > 0) check(nc_get_att_text(id_, v, _att, &s[0]), "variable " + _name);
    s.resize(strnlen(s.c_str(), len));
    return s;
  }

  void read_points() {
    std::vector<double> x, y, z;
    if (var("coordx") >= 0) {
      x = whole<double>("coordx", {nn_});
      y = whole<double>("coordy", {nn_});
      z = whole<double>("coordz", {nn_});
    } else if (nn_ > 0) {
      if (var("coord") < 0)
        fail("coordinates", "no variable coordx, coordy, coordz or coord for the " + std::to_string(nn_) + " nodes of dimension num_nodes");
      const std::vector<double> c = whole<double>("coord", {3, nn_});
      x.assign(c.begin(), c.begin() + std::ptrdiff_t(nn_));
      y.assign(c.begin() + std::ptrdiff_t(nn_), c.begin() + std::ptrdiff_t(2 * nn_));
      z.assign(c.begin() + std::ptrdiff_t(2 * nn_), c.end());
    }
    m_.points.resize(nn_);
    for (std::size_t i = 0; i < nn_; ++i) {
      m_.points[i] = Vec3(x[i], y[i], z[i]);
      if (!m_.points[i].allFinite()) fail("node " + std::to_string(i + 1), "non-finite coordinate");
    }
  }

  /// Element blocks in file order: HEX8 only (null blocks, without elements, are skipped).
  void read_blocks() {
    const std::size_t nb = dim("num_el_blk", false);
    if (nb > 0 && var("eb_prop1") < 0)
      fail("blocks", "no variable eb_prop1 for the ids of the " + std::to_string(nb) + " blocks of dimension num_el_blk");
    if (nb > 0) block_ids_ = ints("eb_prop1", {nb});
    const std::vector<std::string> block_names = names("eb_names", nb);  // (none for nb == 0)
    for (std::size_t b = 0; b < nb; ++b) {
      const std::string k = std::to_string(b + 1), where = "block " + std::to_string(block_ids_[b]);
      const std::size_t n = dim("num_el_in_blk" + k, false);
      block_range_.emplace_back(m_.hexes.size(), n);
      m_.group_names.push_back({3, block_ids_[b], block_names[b].empty() ? "block_" + std::to_string(block_ids_[b]) : block_names[b]});
      if (n == 0) continue;
      const std::size_t npe = dim("num_nod_per_el" + k);
      std::string type = text_attribute("connect" + k, "elem_type");
      std::string upper = type;
      for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
      if (upper.rfind("HEX", 0) != 0 || npe != 8)
        fail(where, "element type '" + type + "' with " + std::to_string(npe) + " nodes; only 8-node hexahedra are read");
      if (n > ne_ - std::min(ne_, m_.hexes.size())) fail(where, "more elements than the header says");
      const std::vector<int> conn = ints("connect" + k, {n, 8});
      for (std::size_t e = 0; e < n; ++e) {
        std::array<int, 8> h;
        for (int j = 0; j < 8; ++j) {
          const int v = conn[e * 8 + std::size_t(j)];
          if (v < 1 || std::size_t(v) > nn_)
            fail(where + " element " + std::to_string(e + 1), "node " + std::to_string(v) + " out of range");
          h[std::size_t(j)] = v - 1;
        }
        m_.hexes.push_back(h);
        tag_.push_back(block_ids_[b]);
      }
    }
    if (m_.hexes.size() != ne_)
      fail("blocks", "the blocks hold " + std::to_string(m_.hexes.size()) + " elements, the header " + std::to_string(ne_));
  }

  /// Cell order: the element id map when it is a permutation of 1..ne (the writer stores the
  /// input order there), else file order.
  void restore_cell_order() {
    const std::size_t ne = m_.hexes.size();
    file_of_.resize(ne);
    std::iota(file_of_.begin(), file_of_.end(), 0);
    if (ne > 0 && var("elem_num_map") >= 0) {
      const std::vector<long long> map = whole<long long>("elem_num_map", {ne});
      std::vector<int> inv(ne, -1);
      bool perm = true;
      for (std::size_t p = 0; p < ne && perm; ++p) {
        const long long c = map[p] - 1;
        if (c < 0 || std::size_t(c) >= ne || inv[std::size_t(c)] >= 0) perm = false;
        else inv[std::size_t(c)] = int(p);
      }
      if (perm) file_of_ = inv;
    }
    cell_at_.resize(ne);
    for (std::size_t c = 0; c < ne; ++c) cell_at_[std::size_t(file_of_[c])] = int(c);
    std::vector<std::array<int, 8>> hexes(ne);
    DataArray t{"gmsh:physical", 1, true, std::vector<double>(ne)};
    for (std::size_t c = 0; c < ne; ++c) {
      hexes[c] = m_.hexes[std::size_t(file_of_[c])];
      t.values[c] = tag_[std::size_t(file_of_[c])];
    }
    m_.hexes.swap(hexes);
    if (!block_ids_.empty()) m_.cell_data.push_back(std::move(t));
  }

  /// Sets of one kind: count dimension `_count`, ids `_ids`, names `_names`, set k's length
  /// `_len`k and entries `_entries`k (and sides `_sides`k for side sets).
  template <class Add>
  void read_sets(const char* _count, const char* _ids, const char* _names, const char* _len, const char* _entries,
                 const char* _sides, const char* _kind, Add&& _add) {
    const std::size_t ns = dim(_count, false);
    if (ns == 0) return;
    if (var(_ids) < 0)
      fail(_kind, std::string("no variable ") + _ids + " for the ids of the " + std::to_string(ns) + " sets of dimension " + _count);
    const std::vector<int> ids = ints(_ids, {ns});
    const std::vector<std::string> nm = names(_names, ns);
    for (std::size_t s = 0; s < ns; ++s) {
      const std::string k = std::to_string(s + 1);
      const std::size_t n = dim(_len + k, false);
      std::vector<int> a, b;
      if (n > 0) a = ints(_entries + k, {n});
      if (n > 0 && _sides) b = ints(_sides + k, {n});
      _add(nm[s].empty() ? std::string(_kind) + "_" + std::to_string(ids[s]) : nm[s], a, b);
    }
  }
  void read_node_sets() {
    read_sets("num_node_sets", "ns_prop1", "ns_names", "num_nod_ns", "node_ns", nullptr, "nodeset",
              [&](const std::string& _n, const std::vector<int>& _a, const std::vector<int>&) {
                NodeSet s{_n, {}};
                for (int v : _a) {
                  if (v < 1 || std::size_t(v) > nn_) fail("node set '" + _n + "'", "node " + std::to_string(v) + " out of range");
                  s.nodes.push_back(v - 1);
                }
                m_.node_sets.push_back(std::move(s));
              });
  }
  void read_element_sets() {
    read_sets("num_elem_sets", "els_prop1", "els_names", "num_ele_els", "elem_els", nullptr, "elemset",
              [&](const std::string& _n, const std::vector<int>& _a, const std::vector<int>&) {
                ElementSet s{_n, {}};
                for (int e : _a) {
                  if (e < 1 || std::size_t(e) > cell_at_.size())
                    fail("element set '" + _n + "'", "element " + std::to_string(e) + " out of range");
                  s.cells.push_back(cell_at_[std::size_t(e - 1)]);
                }
                m_.element_sets.push_back(std::move(s));
              });
  }
  void read_side_sets() {
    read_sets("num_side_sets", "ss_prop1", "ss_names", "num_side_ss", "elem_ss", "side_ss", "sideset",
              [&](const std::string& _n, const std::vector<int>& _a, const std::vector<int>& _b) {
                SideSet s{_n, {}};
                const auto& ex = exodus_side_of_abaqus();
                for (std::size_t i = 0; i < _a.size(); ++i) {
                  if (_a[i] < 1 || std::size_t(_a[i]) > cell_at_.size())
                    fail("side set '" + _n + "'", "element " + std::to_string(_a[i]) + " out of range");
                  const int side = int(std::find(ex.begin(), ex.end(), _b[i]) - ex.begin());
                  if (side >= 6) fail("side set '" + _n + "'", "side " + std::to_string(_b[i]) + " of a hex (1-6 expected)");
                  s.sides.push_back({cell_at_[std::size_t(_a[i] - 1)], side});
                }
                m_.side_sets.push_back(std::move(s));
              });
  }

  /// Nodal and element variables at the last time step.
  void read_variables() {
    const std::size_t nt = dim("time_step", false);
    if (nt == 0) return;
    const std::size_t t = nt - 1;
    const std::size_t nnv = dim("num_nod_var", false);
    const std::vector<std::string> nodal = names("name_nod_var", nnv);
    for (std::size_t k = 0; k < nnv; ++k) {
      const std::string one = "vals_nod_var" + std::to_string(k + 1);
      DataArray a{nodal[k].empty() ? "nodal_" + std::to_string(k + 1) : nodal[k], 1, false, {}};
      const int v = var(one);
      int nd = 0;
      if (v >= 0 && nc_inq_varndims(id_, v, &nd) == NC_NOERR && nd == 3) {
        // meshio writes a k-component array as one variable (time, nodes, components)
        const std::size_t c = shape(v, one, {nt, nn_, any})[2];
        if (c < 1 || c > 64) fail("variable " + one, std::to_string(c) + " components per node (1-64 expected)");
        a.n_components = int(c);
        a.values = slab<double>(one, {t, 0, 0}, {1, nn_, c}, {nt, nn_, c});
      } else if (v >= 0) {
        a.values = slab<double>(one, {t, 0}, {1, nn_}, {nt, nn_});
      } else {
        a.values = slab<double>("vals_nod_var", {t, k, 0}, {1, 1, nn_}, {nt, nnv, nn_});  // the old, combined layout
      }
      m_.point_data.push_back(std::move(a));
    }
    const std::size_t nev = dim("num_elem_var", false);
    const std::vector<std::string> elem = names("name_elem_var", nev);
    // which block has which variable: from the variable names, once (a variable a block lacks
    // reads as 0, as the truth table allows)
    std::map<std::pair<std::size_t, std::size_t>, std::string> values_of;
    for (const auto& [name, id] : var_) {
      unsigned long k = 0, b = 0;
      int used = 0;
      if (std::sscanf(name.c_str(), "vals_elem_var%lueb%lu%n", &k, &b, &used) == 2 && std::size_t(used) == name.size() && k >= 1 &&
          k <= nev && b >= 1 && b <= block_range_.size())
        values_of[{k - 1, b - 1}] = name;
    }
    std::vector<DataArray> arrays(nev);
    for (std::size_t k = 0; k < nev; ++k)
      arrays[k] = DataArray{elem[k].empty() ? "element_" + std::to_string(k + 1) : elem[k], 1, false, std::vector<double>(cell_at_.size(), 0.0)};
    for (const auto& [kb, name] : values_of) {
      const auto [first, n] = block_range_[kb.second];
      if (n == 0) continue;
      const std::vector<double> v = slab<double>(name, {t, 0}, {1, n}, {nt, n});
      for (std::size_t e = 0; e < n; ++e) arrays[kb.first].values[std::size_t(cell_at_[first + e])] = v[e];
    }
    for (auto& a : arrays) m_.cell_data.push_back(std::move(a));
  }

  const std::string& path_;
  int id_ = -1;
  bool nc4_ = false;
  std::uint64_t size_ = 0, plain_ = 0, packed_ = 0;
  std::map<std::string, int> var_;
  std::size_t nn_ = 0, ne_ = 0;
  MeshData m_;
  std::vector<int> block_ids_, tag_, file_of_, cell_at_;
  std::vector<std::pair<std::size_t, std::size_t>> block_range_;  ///< per block: first element (file order), count
};
#endif

}  // namespace detail

/// True when this build reads and writes Exodus II.
constexpr bool exodus_available() {
#if defined(HEXCUT_WITH_EXODUS)
  return true;
#else
  return false;
#endif
}

/// Reads an Exodus II file of HEX8 element blocks. Throws IoError on any problem.
inline MeshData read_exodus(const std::string& _path) {
#if !defined(HEXCUT_WITH_EXODUS)
  throw IoError(_path, "format", "Exodus II support was not built (install libexodusii-dev and rebuild)");
#else
  return detail::ExodusReader(_path).run();
#endif
}

}  // namespace hexcut
