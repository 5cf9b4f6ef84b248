// The two starts of a best-of-both leg (GeodesicOptions::start), each searched
// and relaxed on its own thread at the same time (issue 13: the latency of one
// path, as in a ParaView handle drag, on a machine whose other cores are idle).
//
// The starts do not depend on each other: each has its own search and
// relaxation scratch memory and reads only the shared, immutable mesh and
// search graph, so each gives the bits it gives on one thread, and the caller
// picks the shorter exactly as it does after computing them in turn.
//
// The calling thread runs the first start and alone calls the progress
// callback: a GUI's callback never runs elsewhere. While it waits for the
// second it keeps asking `keepGoing`, so that cancelling still works; a
// cancel stops both starts at their next relaxation pass.
#pragma once

#include <atomic>
#include <functional>

namespace geodesic {

// One start's work. It polls `cancel` (at each relaxation pass) and stops when
// it is set; it may set it itself (its caller cancelled, or it failed).
using StartJob = std::function<void(std::atomic<bool>& cancel)>;

// Runs `first` on the calling thread and `second` on a new one, and returns
// when both have finished. Returns false (nothing done) when no thread could
// be started: the caller then runs the two in turn. An exception of either
// job (std::bad_alloc) is rethrown here once both have stopped.
bool runBothStartsAtOnce(const StartJob& first, const StartJob& second,
                         const std::function<bool()>& keepGoing);

}  // namespace geodesic
