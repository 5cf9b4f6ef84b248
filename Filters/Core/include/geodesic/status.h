// Error reporting of the geodesic core: no exceptions cross the API.
#pragma once

#include <string>

namespace geodesic {

enum class StatusCode {
  Ok = 0,
  InvalidMesh,      // empty mesh, bad indices, NaN coordinates, ...
  InvalidEndpoint,  // out-of-range id, NaN coordinate, ...
  Disconnected,     // endpoints on different connected components
  NotConverged,     // cancelled by the caller: no path (an iteration cap reached is not an
                    // error: the path is given, with locallyShortest false and its reason)
};

struct Status {
  StatusCode code = StatusCode::Ok;
  std::string message;  // says what was wrong and what to do

  bool ok() const { return code == StatusCode::Ok; }
  static Status success() { return {}; }
  static Status error(StatusCode c, std::string m) { return {c, std::move(m)}; }
};

}  // namespace geodesic
