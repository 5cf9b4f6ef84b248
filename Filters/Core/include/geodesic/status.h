// Error reporting of the geodesic core: no exceptions cross the API.
#pragma once

#include <string>

namespace geodesic {

enum class StatusCode {
  Ok = 0,
  InvalidMesh,      // empty mesh, bad indices, NaN coordinates, ...
  InvalidEndpoint,  // out-of-range id, NaN coordinate, ...
  Disconnected,     // endpoints on different connected components
  NotConverged,     // iteration cap reached (the path is still valid)
};

struct Status {
  StatusCode code = StatusCode::Ok;
  std::string message;  // says what was wrong and what to do

  bool ok() const { return code == StatusCode::Ok; }
  static Status success() { return {}; }
  static Status error(StatusCode c, std::string m) { return {c, std::move(m)}; }
};

}  // namespace geodesic
