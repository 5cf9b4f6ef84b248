// The two relaxations of a best-of-both leg (GeodesicOptions::start) at the
// same time, each on its own thread (issue 13: the latency of one path, as in
// a ParaView handle drag, on a machine whose other cores are idle).
//
// The relaxations do not depend on each other: each has its own PathRelaxer
// (scratch memory) and reads only the shared, immutable mesh, so each gives
// the bits it gives on one thread, and the caller picks the shorter exactly
// as it does after relaxing them in turn.
//
// The calling thread relaxes the first path and alone calls the progress
// callback: a GUI's callback never runs elsewhere. While it waits for the
// second it keeps asking `keepGoing`, so that cancelling still works; a
// cancel stops both relaxations at their next pass.
#pragma once

#include <functional>
#include <vector>

#include "path_relaxer.h"

namespace geodesic {

struct BothStartsReport {
  RelaxationReport first, second;
};

// Returns false (nothing done) when no thread could be started: the caller
// then relaxes the two paths in turn. An exception of either relaxation
// (std::bad_alloc) is rethrown here once both have stopped.
bool relaxBothStartsAtOnce(PathRelaxer& firstRelaxer, std::vector<SurfacePoint>& first,
                           PathRelaxer& secondRelaxer, std::vector<SurfacePoint>& second,
                           int maxPasses, double lengthTolerance, const FanOptions& fan,
                           const std::function<bool(int)>& onFirstPass,
                           const std::function<bool()>& keepGoing, BothStartsReport& report);

}  // namespace geodesic
