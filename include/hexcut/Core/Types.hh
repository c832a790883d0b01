#pragma once
/// \file Types.hh
/// Basic vocabulary shared by every hexcut header: points, the error type.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace hexcut {

using Vec3 = Eigen::Vector3d;

/// Every failure hexcut reports on bad input. what() is one line: "<file>: <where>: <reason>".
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& _msg) : std::runtime_error(_msg) {}
};

/// A reader's error: names the file, the place (line or byte) and what is wrong.
class IoError : public Error {
public:
  IoError(const std::string& _file, const std::string& _where, const std::string& _reason)
      : Error(_file + ": " + (_where.empty() ? std::string() : _where + ": ") + _reason),
        file_(_file), where_(_where), reason_(_reason) {}
  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }

private:
  std::string file_, where_, reason_;
};

/// A tool surface that cannot be used (open, non-manifold, self-intersecting, ...).
class ToolError : public Error {
public:
  using Error::Error;
};

/// The tool swallows every hex of the mesh it cuts (of the whole mesh: an error; of one body of
/// several: that body goes, HexCutterT).
class SwallowedError : public Error {
public:
  using Error::Error;
};

/// The cut could not reach a valid mesh (an inverted or twisted hex, a hex inside the tool or a
/// non-manifold boundary remains after every relaxation step). what() names where.
class InvalidCutError : public Error {
public:
  using Error::Error;
};

} // namespace hexcut
