#pragma once
/// \file IOCommon.hh
/// Pieces shared by the mesh file readers and writers: a bounds-checked cursor over a file held
/// in memory (ASCII tokens and binary values), error locations, the structural checks every
/// reader applies, and the write-to-temp-then-rename file the writers use.
#include <hexcut/Core/Types.hh>
#include <hexcut/IO/MeshData.hh>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <random>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hexcut {
namespace detail {

// --- reading -------------------------------------------------------------------------------------

/// The whole file in memory. Missing, unreadable or non-regular files are an IoError.
inline std::string read_whole_file(const std::string& _path) {
  std::error_code ec;
  auto st = std::filesystem::status(_path, ec);
  if (ec || !std::filesystem::exists(st))
    throw IoError(_path, "open", "cannot open file: no such file");
  if (!std::filesystem::is_regular_file(st))
    throw IoError(_path, "open", "cannot open file: not a regular file");
  std::FILE* f = std::fopen(_path.c_str(), "rb");
  if (!f) throw IoError(_path, "open", std::string("cannot open file: ") + std::strerror(errno));
  // The reported size is only a hint (the file may change under us): read until EOF.
  std::string buf;
  auto hint = std::filesystem::file_size(_path, ec);
  size_t cap = ec ? size_t(1 << 16) : size_t(hint) + 1;
  size_t len = 0;
  for (;;) {
    buf.resize(cap);
    len += std::fread(&buf[len], 1, cap - len, f);
    if (len < cap) break;
    cap *= 2;
  }
  buf.resize(len);
  bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw IoError(_path, "byte " + std::to_string(buf.size()), "read error");
  return buf;
}

inline bool is_space(char _c) {
  return _c == ' ' || _c == '\n' || _c == '\r' || _c == '\t' || _c == '\v' || _c == '\f';
}

inline bool iequals(std::string_view _a, std::string_view _b) {
  if (_a.size() != _b.size()) return false;
  for (size_t i = 0; i < _a.size(); ++i) {
    char a = _a[i], b = _b[i];
    if (a >= 'A' && a <= 'Z') a = char(a - 'A' + 'a');
    if (b >= 'A' && b <= 'Z') b = char(b - 'A' + 'a');
    if (a != b) return false;
  }
  return true;
}

/// A token quoted for an error message: short, and binary garbage made visible.
inline std::string quote_text(std::string_view _s) {
  std::string out = "'";
  size_t n = std::min<size_t>(_s.size(), 40);
  for (size_t i = 0; i < n; ++i) {
    unsigned char c = static_cast<unsigned char>(_s[i]);
    if (c >= 32 && c < 127) out += char(c);
    else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  if (_s.size() > n) out += "...";
  return out + "'";
}

/// A message as one printable line: line breaks and tabs become spaces, other control
/// characters (a file's bytes quoted in a message) become \xNN, so a terminal or a log reader
/// sees exactly one line.
inline std::string one_line(const std::string& _msg) {
  std::string out;
  out.reserve(_msg.size());
  for (char ch : _msg) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '\n' || c == '\r' || c == '\t') out += ' ';
    else if (c < 32 || c == 127) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else out += ch;
  }
  return out;
}

/// Cursor over a file in memory. Every read is bounds-checked; every failure is an IoError whose
/// location is "line N" (ASCII files; computed only when an error happens) or "byte N" (binary).
class Cursor {
public:
  Cursor(const std::string& _path, const std::string& _buf)
      : path_(_path), b_(_buf.data()), p_(_buf.data()), e_(_buf.data() + _buf.size()) {}

  const std::string& path() const { return path_; }
  const char* pos() const { return p_; }
  void set_pos(const char* _p) { p_ = _p; }
  size_t offset() const { return size_t(p_ - b_); }
  size_t offset(const char* _p) const { return size_t(_p - b_); }
  const char* at(size_t _offset) const { return b_ + _offset; }
  size_t remaining() const { return size_t(e_ - p_); }
  size_t size() const { return size_t(e_ - b_); }
  bool binary_locations() const { return binary_; }
  void set_binary_locations(bool _b) { binary_ = _b; }

  std::string where(const char* _p) const {
    if (binary_) return "byte " + std::to_string(_p - b_);
    size_t line = 1 + size_t(std::count(b_, _p, '\n'));
    return "line " + std::to_string(line);
  }
  std::string where() const { return where(p_); }
  [[noreturn]] void fail(const char* _p, const std::string& _reason) const {
    throw IoError(path_, where(_p), _reason);
  }
  [[noreturn]] void fail(const std::string& _reason) const { fail(p_, _reason); }

  void skip_ws() {
    while (p_ < e_ && is_space(*p_)) ++p_;
  }
  bool at_end() {
    skip_ws();
    return p_ == e_;
  }
  /// Next whitespace-delimited token; empty at the end of the file. tok_ marks where it began.
  std::string_view token() {
    skip_ws();
    tok_ = p_;
    while (p_ < e_ && !is_space(*p_)) ++p_;
    return std::string_view(tok_, size_t(p_ - tok_));
  }
  std::string_view peek_token() {
    const char* save = p_;
    auto t = token();
    p_ = save;
    return t;
  }
  const char* token_pos() const { return tok_; }

  /// A token that must be there; `_what` names what was expected.
  std::string_view need_token(const std::string& _what) {
    auto t = token();
    if (t.empty()) fail("unexpected end of file, expected " + _what);
    return t;
  }

  /// Rest of the current line, without the line break; moves past it.
  std::string_view line() {
    const char* s = p_;
    while (p_ < e_ && *p_ != '\n') ++p_;
    const char* t = p_;
    if (p_ < e_) ++p_;
    while (t > s && (t[-1] == '\r' || t[-1] == ' ' || t[-1] == '\t')) --t;
    return std::string_view(s, size_t(t - s));
  }
  /// Only blanks may remain on this line; move past its line break (binary data follows it).
  void end_line() {
    while (p_ < e_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) ++p_;
    if (p_ == e_) return;
    if (*p_ != '\n') fail("unexpected " + quote_text(std::string_view(p_, std::min<size_t>(remaining(), 20))) + " at end of line");
    ++p_;
  }

  long long integer(const std::string& _what) {
    auto t = token();
    if (t.empty()) fail("unexpected end of file, expected " + _what);
    return to_integer(t, _what);
  }
  long long to_integer(std::string_view _t, const std::string& _what) const {
    const char* s = _t.data();
    const char* e = s + _t.size();
    if (s < e && *s == '+') ++s;
    long long v = 0;
    auto r = std::from_chars(s, e, v);
    if (r.ec == std::errc::result_out_of_range) fail(_t.data(), _what + " " + quote_text(_t) + " is out of range");
    if (r.ec != std::errc() || r.ptr != e) fail(_t.data(), "expected " + _what + " (an integer), got " + quote_text(_t));
    return v;
  }
  double real(const std::string& _what) {
    auto t = token();
    if (t.empty()) fail("unexpected end of file, expected " + _what);
    return to_real(t, _what);
  }
  double to_real(std::string_view _t, const std::string& _what) const {
    const char* s = _t.data();
    const char* e = s + _t.size();
    if (s < e && *s == '+') ++s;
    double v = 0;
    auto r = std::from_chars(s, e, v);
    if (r.ec == std::errc::result_out_of_range) {
      // from_chars reports under/overflow without a usable value; strtod gives 0 or +-inf.
      std::string tmp(_t);
      v = std::strtod(tmp.c_str(), nullptr);
    } else if (r.ec != std::errc() || r.ptr != e)
      fail(_t.data(), "expected " + _what + " (a number), got " + quote_text(_t));
    return v;
  }
  /// A count: non-negative, and small enough that `_min_bytes_each` bytes per item fit in the rest
  /// of the file. Checked before anything is allocated, so absurd counts fail at once.
  size_t count(long long _v, const char* _p, const std::string& _what, double _min_bytes_each) const {
    if (_v < 0) fail(_p, "negative " + _what + " " + std::to_string(_v));
    if (_v > std::numeric_limits<int>::max())
      fail(_p, _what + " " + std::to_string(_v) + " is too large (hexcut indexes with int)");
    if (double(_v) * _min_bytes_each > double(remaining()) + 1.0)
      fail(_p, _what + " " + std::to_string(_v) + " cannot fit in the rest of the file (" +
                   std::to_string(remaining()) + " bytes remain)");
    return size_t(_v);
  }
  size_t read_count(const std::string& _what, double _min_bytes_each) {
    long long v = integer(_what);
    return count(v, tok_, _what, _min_bytes_each);
  }

  // Binary values. need() first, for one clear message per array; get<T>() checks again, so a
  // count that disagrees with the bytes checked can never read past the buffer.
  void need(size_t _bytes, const std::string& _what) const {
    if (_bytes > remaining())
      fail("unexpected end of file in " + _what + ": " + std::to_string(_bytes) + " bytes needed, " +
           std::to_string(remaining()) + " remain");
  }
  template <class T>
  T get(bool _swap) {
    if (sizeof(T) > remaining()) fail("unexpected end of file in binary data");
    T v;
    unsigned char tmp[sizeof(T)];
    std::memcpy(tmp, p_, sizeof(T));
    if (_swap) std::reverse(tmp, tmp + sizeof(T));
    std::memcpy(&v, tmp, sizeof(T));
    p_ += sizeof(T);
    return v;
  }
  void skip(size_t _bytes) { p_ += _bytes; }

private:
  std::string path_;
  const char* b_;
  const char* p_;
  const char* e_;
  const char* tok_ = nullptr;
  bool binary_ = false;
};

inline bool host_is_little_endian() {
  const unsigned one = 1;
  unsigned char c;
  std::memcpy(&c, &one, 1);
  return c == 1;
}

/// Coordinates must be finite: a NaN or an infinity would poison every predicate downstream.
inline void check_finite_point(const Cursor& _c, const char* _p, const Vec3& _x, size_t _index) {
  if (!std::isfinite(_x[0]) || !std::isfinite(_x[1]) || !std::isfinite(_x[2])) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "point %zu has a non-finite coordinate (%g %g %g)", _index, _x[0],
                  _x[1], _x[2]);
    _c.fail(_p, buf);
  }
}

/// There is a hex, and every hex references 8 distinct existing points. `_where_cell` gives
/// the cell's location.
inline void check_hexes(const std::string& _path, const MeshData& _m,
                        const std::function<std::string(size_t)>& _where_cell) {
  if (_m.hexes.empty()) throw IoError(_path, "", "no hexahedra in the mesh");
  const long long np = static_cast<long long>(_m.points.size());
  for (size_t c = 0; c < _m.hexes.size(); ++c) {
    const auto& h = _m.hexes[c];
    for (int i = 0; i < 8; ++i) {
      if (h[i] < 0 || h[i] >= np)
        throw IoError(_path, _where_cell(c),
                      "cell " + std::to_string(c) + ": point index " + std::to_string(h[i]) +
                          " out of range (the file has " + std::to_string(np) + " points)");
      for (int j = 0; j < i; ++j)
        if (h[j] == h[i])
          throw IoError(_path, _where_cell(c),
                        "cell " + std::to_string(c) + ": point index " + std::to_string(h[i]) +
                            " repeated (nodes " + std::to_string(j) + " and " + std::to_string(i) +
                            "); a hexahedron needs 8 distinct points");
    }
  }
}

/// "3 cells" / "1 cell".
inline std::string plural(size_t _n, const char* _word) {
  return std::to_string(_n) + " " + _word + (_n == 1 ? "" : "s");
}

// --- writing -------------------------------------------------------------------------------------

/// The data a writer is given must be consistent; a writer never writes a file a reader rejects.
inline void check_for_write(const std::string& _path, const MeshData& _m) {
  for (size_t i = 0; i < _m.points.size(); ++i)
    if (!_m.points[i].allFinite())
      throw IoError(_path, "point " + std::to_string(i), "non-finite coordinate, not written");
  const long long np = static_cast<long long>(_m.points.size());
  for (size_t c = 0; c < _m.hexes.size(); ++c)
    for (int i = 0; i < 8; ++i)
      if (_m.hexes[c][i] < 0 || _m.hexes[c][i] >= np)
        throw IoError(_path, "cell " + std::to_string(c),
                      "point index " + std::to_string(_m.hexes[c][i]) + " out of range (" +
                          std::to_string(np) + " points), not written");
  auto check_arrays = [&](const std::vector<DataArray>& _arrays, size_t _n, const char* _kind) {
    for (const auto& a : _arrays) {
      if (a.n_components < 1)
        throw IoError(_path, std::string(_kind) + " array '" + a.name + "'",
                      "n_components " + std::to_string(a.n_components) + " < 1, not written");
      if (a.values.size() != _n * size_t(a.n_components))
        throw IoError(_path, std::string(_kind) + " array '" + a.name + "'",
                      std::to_string(a.values.size()) + " values, expected " +
                          std::to_string(_n) + " x " + std::to_string(a.n_components) +
                          ", not written");
    }
  };
  check_arrays(_m.point_data, _m.points.size(), "point");
  check_arrays(_m.cell_data, _m.hexes.size(), "cell");
  // sets name existing entities (the writers index with them)
  const long long nc = static_cast<long long>(_m.hexes.size());
  for (const auto& s : _m.node_sets)
    for (int v : s.nodes)
      if (v < 0 || v >= np) throw IoError(_path, "node set '" + s.name + "'", "node " + std::to_string(v) + " out of range, not written");
  for (const auto& s : _m.element_sets)
    for (int c : s.cells)
      if (c < 0 || c >= nc) throw IoError(_path, "element set '" + s.name + "'", "cell " + std::to_string(c) + " out of range, not written");
  for (const auto& s : _m.side_sets)
    for (const auto& sd : s.sides)
      if (sd[0] < 0 || sd[0] >= nc || sd[1] < 0 || sd[1] > 5)
        throw IoError(_path, "side set '" + s.name + "'",
                      "side (" + std::to_string(sd[0]) + ", " + std::to_string(sd[1]) + ") out of range, not written");
}

/// Shortest decimal form that reads back to the same double (std::to_chars round-trip guarantee).
inline void append_real(std::string& _out, double _v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, _v);
  _out.append(buf, r.ptr);
}
inline void append_int(std::string& _out, long long _v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, _v);
  _out.append(buf, r.ptr);
}

/// Integral arrays are written as integers only if every value really is one and fits `_max`.
inline bool all_integers(const std::vector<double>& _v, double _max) {
  for (double x : _v)
    if (!(std::floor(x) == x) || x > _max || x < -_max - 1) return false;
  return true;
}

/// Temporary files being written, kept where a signal handler can reach them without
/// allocating: fixed slots of fixed-size paths.
struct TempRegistry {
  static constexpr int slots = 32;
  static constexpr std::size_t max_path = 4096;
  char path[slots][max_path];
  volatile std::sig_atomic_t used[slots];
};
inline TempRegistry& temp_registry() {
  static TempRegistry r{};
  return r;
}
/// The slot holding `_path`, or -1 when all are taken or the path is too long (the file is then
/// still removed on every error, only not on a signal).
inline int register_temp(const std::string& _path) {
  auto& r = temp_registry();
  if (_path.size() + 1 > TempRegistry::max_path) return -1;
  for (int i = 0; i < TempRegistry::slots; ++i)
    if (!r.used[i]) {
      std::memcpy(r.path[i], _path.c_str(), _path.size() + 1);
      r.used[i] = 1;
      return i;
    }
  return -1;
}
inline void unregister_temp(int _slot) {
  if (_slot >= 0) temp_registry().used[_slot] = 0;
}
extern "C" inline void remove_temps_and_reraise(int _sig) {
  auto& r = temp_registry();
  for (int i = 0; i < TempRegistry::slots; ++i)
    if (r.used[i]) ::unlink(r.path[i]);
  std::signal(_sig, SIG_DFL);
  std::raise(_sig);
}

class AtomicFile;
/// While one is alive on this thread, AtomicFile::commit() closes its temporary but leaves the
/// rename to commit_all(): a run writing several files replaces none of them unless all were
/// written. Destroyed without commit_all(), it removes the temporaries; no final file is touched.
class CommitGroup {
public:
  CommitGroup() : outer_(current()) { current() = this; }
  ~CommitGroup() {
    current() = outer_;
    for (auto& p : pending_) { std::remove(p.tmp.c_str()); unregister_temp(p.slot); }
  }
  CommitGroup(const CommitGroup&) = delete;
  CommitGroup& operator=(const CommitGroup&) = delete;
  /// Renames every temporary onto its final path, in the order written.
  void commit_all() {
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      auto& p = pending_[i];
      if (std::rename(p.tmp.c_str(), p.path.c_str()) != 0)
        throw IoError(p.path, "rename", std::string("cannot rename temporary file: ") + std::strerror(errno));
      unregister_temp(p.slot);
      p.tmp.clear();
    }
    pending_.clear();
  }
  static CommitGroup*& current() {
    thread_local CommitGroup* g = nullptr;
    return g;
  }

private:
  friend class AtomicFile;
  struct Pending { std::string path, tmp; int slot; };
  std::vector<Pending> pending_;
  CommitGroup* outer_;
};

/// Random bits for the names of scratch files. Creation is exclusive (O_EXCL) anyway; an
/// unpredictable name also keeps anyone from making a writer give up by planting links at the
/// names it would try. One engine per process, seeded from std::random_device; tests reseed it
/// to know the names a writer will try.
inline std::mt19937_64& scratch_random() {
  static std::mt19937_64 rng = [] {
    std::random_device rd;
    return std::mt19937_64((uint64_t(rd()) << 32) ^ uint64_t(rd()) ^
                           uint64_t(std::chrono::steady_clock::now().time_since_epoch().count()));
  }();
  return rng;
}
inline std::mutex& scratch_random_mutex() {
  static std::mutex m;
  return m;
}

/// The scratch name beside `_path` for random bits `_r`: `_path` + `_tag` + 12 hex digits.
inline std::string scratch_name(const std::string& _path, const char* _tag, std::uint64_t _r) {
  char suffix[24];
  std::snprintf(suffix, sizeof suffix, "%012llx", static_cast<unsigned long long>(_r & 0xffffffffffffULL));
  return _path + _tag + suffix;
}
/// A fresh scratch name beside `_path` (the next draw of scratch_random()).
inline std::string scratch_name(const std::string& _path, const char* _tag) {
  std::uint64_t r;
  {
    std::lock_guard<std::mutex> lock(scratch_random_mutex());
    r = scratch_random()();
  }
  return scratch_name(_path, _tag, r);
}

/// How many fresh names a writer tries before it gives up (each one taken by another file).
constexpr int scratch_attempts = 16;

/// A file written as "<path>.tmp-XXXXXXXXXXXX" and renamed onto `path` by commit(): a failed
/// or interrupted write never leaves a half-written file under the final name. The temporary
/// is created exclusively (never through an existing name, a planted link included) under a
/// random name in the target's folder. Writes are buffered. The temporary is registered for
/// remove_temp_files_on_signal().
class AtomicFile {
public:
  explicit AtomicFile(const std::string& _path) : path_(_path) {
    // no signal between creating the temporary and registering it, or a SIGINT there would
    // leave it behind: the signals the handler covers wait until it is registered
    sigset_t block, old;
    sigemptyset(&block);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
    pthread_sigmask(SIG_BLOCK, &block, &old);
    for (int attempt = 0; attempt < scratch_attempts && !f_; ++attempt) {
      tmp_ = scratch_name(_path, ".tmp-");
      f_ = std::fopen(tmp_.c_str(), "wbx");  // "x": O_EXCL, never clobber an existing file
      if (!f_ && errno != EEXIST) break;
    }
    const int open_errno = errno;
    if (f_) slot_ = register_temp(tmp_);
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (!f_)
      throw IoError(_path, "open", std::string("cannot create temporary file: ") + std::strerror(open_errno));
    buf_.reserve(1 << 20);
  }
  ~AtomicFile() {
    if (f_) std::fclose(f_);
    if (!committed_) { std::remove(tmp_.c_str()); unregister_temp(slot_); }
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The buffer to append to; call maybe_flush() now and then.
  std::string& buf() { return buf_; }
  void maybe_flush() {
    if (buf_.size() >= (1 << 20)) flush();
  }
  void flush() {
    if (!buf_.empty() && std::fwrite(buf_.data(), 1, buf_.size(), f_) != buf_.size())
      throw IoError(path_, "write", std::string("write failed: ") + std::strerror(errno));
    buf_.clear();
  }
  void commit() {
    flush();
    int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0) throw IoError(path_, "write", std::string("write failed: ") + std::strerror(errno));
    if (CommitGroup* g = CommitGroup::current()) {
      g->pending_.push_back({path_, tmp_, slot_});  // the group renames or removes it now
      committed_ = true;
      return;
    }
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
      throw IoError(path_, "rename", std::string("cannot rename temporary file: ") + std::strerror(errno));
    unregister_temp(slot_);
    committed_ = true;
  }

private:
  std::string path_, tmp_;
  int slot_ = -1;
  std::FILE* f_ = nullptr;
  std::string buf_;
  bool committed_ = false;
};

/// A scratch file beside `_target` that a library writes by name (the Exodus writer): created
/// exclusively under a fresh random name, registered for remove_temp_files_on_signal() and
/// removed on every way out. Only a file this object created is ever removed.
class ScratchFile {
public:
  /// `_create(name)` creates the file and returns true, or returns false; it must fail when
  /// the name exists (O_EXCL, NC_NOCLOBBER), so it never writes through a planted link. A name
  /// that exists is given up for a fresh one; any other failure is an IoError.
  template <class Create>
  ScratchFile(const std::string& _target, const char* _tag, Create&& _create) {
    sigset_t block, old;  // as in AtomicFile: no signal between creation and registration
    sigemptyset(&block);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
    pthread_sigmask(SIG_BLOCK, &block, &old);
    bool taken = false;
    for (int attempt = 0; attempt < scratch_attempts; ++attempt) {
      const std::string name = scratch_name(_target, _tag);
      if (_create(name)) {
        path_ = name;
        slot_ = register_temp(path_);
        break;
      }
      struct stat st;
      taken = ::lstat(name.c_str(), &st) == 0;
      if (!taken) break;  // not a name clash: the folder refuses
    }
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    if (path_.empty())
      throw IoError(_target, "open", taken ? "cannot create a scratch file beside it: every name tried was taken"
                                           : "cannot create a scratch file beside it");
  }
  ~ScratchFile() {
    ::unlink(path_.c_str());
    unregister_temp(slot_);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& path() const { return path_; }

private:
  std::string path_;
  int slot_ = -1;
};

/// Big-endian binary output (legacy VTK's byte order).
template <class T>
inline void append_be(std::string& _out, T _v) {
  unsigned char tmp[sizeof(T)];
  std::memcpy(tmp, &_v, sizeof(T));
  if (host_is_little_endian()) std::reverse(tmp, tmp + sizeof(T));
  _out.append(reinterpret_cast<const char*>(tmp), sizeof(T));
}

} // namespace detail

/// For programs: on SIGINT, SIGTERM or SIGHUP, removes the temporary files of writes in flight,
/// then ends the process by the signal as before. The library never installs handlers itself.
inline void remove_temp_files_on_signal() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, detail::remove_temps_and_reraise);
}

/// Writes `_text` to `_path` through a temporary file in the same folder.
inline void write_text_file(const std::string& _path, const std::string& _text) {
  detail::AtomicFile f(_path);
  f.buf() = _text;
  f.commit();
}

} // namespace hexcut
