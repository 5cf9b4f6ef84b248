// The globally shortest path between two surface points, with a certificate:
// exact window propagation, pruned like A* by the length of a known path.
//
// Citations: J. Mitchell, D. Mount, C. Papadimitriou, "The discrete geodesic
// problem", SIAM J. Comput. 16(4), 1987 (windows: intervals of an edge reached
// by straight rays from one unfolded source, plus pseudo-sources at saddle
// and boundary vertices); V. Surazhsky, T. Surazhsky, D. Kirsanov,
// S. Gortler, H. Hoppe, "Fast exact and approximate geodesics on meshes",
// SIGGRAPH 2005 (the window parametrization: interval [b0, b1], source image
// (sx, sy) in the edge's frame, distance sigma at the source); S.-Q. Xin,
// G.-J. Wang, "Improving Chen and Han's algorithm on the discrete geodesic
// problem", ACM TOG 28(4), 2009 (ICH: no window-window intersection, windows
// are filtered against the best known distances of vertices instead).
//
// Why this method: ICH-style filtering needs no window intersection or
// interval bookkeeping per edge, so it is short and its pruning rule has a
// one-line proof (below); the exact distance function is the same as MMP's.
// For one source and one target it is pruned like A*: every window carries a
// lower bound on any path through it to the target (its smallest distance
// plus the straight-line distance from its interval to the target), and
// windows whose bound reaches the length U of a known path (the local
// geodesic the relaxation already found) are dropped. The search stops when
// no window or pseudo-source left can beat the best path found; that lower
// bound is the certificate.
//
// Windows on the same edge are also trimmed against each other where one's
// distance is smaller (window_overlap.h), as in MMP. Adjacent windows with the
// same source image, into the same face, are merged: their rays were split
// at a flat vertex (angle sum 2 pi: the unfoldings on both sides agree) and
// form one cone again. Without this a window would split at every vertex it
// passes and never join again, and the windows per edge would grow with the
// number of vertices between the edge and the source (finely subdivided or
// planar regions). Each absorbed window keeps its own parent for the
// trace-back.
//
// Filtering (trimming) rule. Let d(X) be the length of a path found to vertex
// X (an upper bound on its distance). On an edge X..Y, the part of a window
// where d(X) + |X p| < sigma + |I p| is strictly beaten by the path through X:
// no shortest path crosses there through this window, so that part is cut
// off. Since sigma + |I p| - |X p| never increases as p moves away from X, the
// beaten part is an interval at X's end; likewise at Y's end. The order in
// which windows are processed does not matter for correctness (pseudo-sources
// whose distance improves are processed again), only for speed.
//
// Every vertex and target distance recorded is the length of a real surface
// path (a straight ray of a window, or the ray to the nearer end of a window
// and then straight within one face, or a vertex's path and then along the
// target's edge), so the result is never shorter than the true distance, and
// the trace-back reproduces it.
//
// A target inside an edge is also offered from the edge's ends: a shortest
// path that passes a flat vertex in line with the edge runs along it, and
// that ray is in no window (the windows beside it enter the edge's faces
// without crossing the edge), so without it the target would be reached
// only by longer paths, and a longer path certified.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {

struct ExactSearchOptions {
  // Stop after this many windows (0: 64 per face plus a million); the result
  // is then the best path found, not certified.
  std::int64_t windowLimit = 0;
  // Called now and then with the fraction of the way from the first lower
  // bound to the final one; return false to cancel.
  std::function<bool(double)> progress;
};

struct ExactSearchResult {
  bool certified = false;    // no surface path is shorter (within rounding)
  bool cancelled = false;
  bool improved = false;     // `path` is shorter than the given upper bound
  double length = 0;         // best length found (the bound if not improved)
  double lowerBound = 0;     // proven: no path is shorter than this
  std::vector<SurfacePoint> path;  // when improved: source .. target
  std::string reason;        // why not certified
  std::int64_t windows = 0;  // windows created
};

class ExactGeodesicSearch {
 public:
  explicit ExactGeodesicSearch(const TriangleMesh& mesh);

  // Searches for a path from `source` to `target` shorter than `upperBound`
  // (the length of a known path between them; infinity if none).
  ExactSearchResult shortestPath(const SurfacePoint& source, const SurfacePoint& target,
                                 double upperBound, const ExactSearchOptions& options = {});

  // Heap memory held now (the largest query so far: buffers are reused).
  std::size_t memoryBytes() const;

 private:
  // A window on edge `edge` that propagates into face `face`. Frame: the
  // edge's first vertex at x = 0, its second at x = L, `face` at y > 0; the
  // rays come from the source image (sx, sy), sy < 0, at distance sigma.
  struct Window {
    double b0, b1;
    double sx, sy;
    double sigma;
    int edge, face;  // face: TriangleMesh::kNone when nothing lies across
    // >= 0: the window it was propagated from; -1: emitted by the source
    // point; <= -2: emitted by pseudo-source vertex -2 - parent.
    int parent;
    int next;      // the next window on the same edge (or in an absorbed list), or -1
    int absorbed;  // windows merged into this one (a list through next), or -1
    bool propagated;
  };
  // Where a recorded distance comes from: through window `window` at
  // abscissa x of its edge, then straight; or (window < 0) straight from the
  // emitter encoded as in Window::parent.
  struct Origin {
    int window = -1;
    double x = 0;
    int emitter = -1;
    // The window's rays pass on both sides of the point (it lies strictly
    // inside the window's cone): a pseudo-source reached so only needs to
    // emit into its shadow.
    bool straight = false;
  };

  void prepareMesh();
  // Emits from pseudo-source v into the faces of its shadow only: the
  // directions more than pi (either way round) from the arrival direction,
  // which no ray passing beside v reaches (Mitchell-Mount-Papadimitriou).
  // False when v's arrival does not allow it (then v emits everywhere).
  bool emitShadow(int v, double d);
  void reset(const SurfacePoint& source, const SurfacePoint& target, double upperBound);
  // Emits full-edge windows from point p (at distance sigma) of face f.
  void emit(int f, const Vec3& p, const SurfacePoint& where, double sigma, int emitter);
  void propagate(int w);
  // Builds, filters and records a window on edge `edge` that propagates into
  // `face` (kNone: nothing across).
  void addWindow(int edge, int face, double b0, double b1, double sx, double sy, double sigma,
                 int parent);
  bool trim(Window& w) const;
  // Record d if it beats the vertex's (or the target's) distance; true if so.
  bool offerVertex(int v, double d, const Origin& origin);
  // Queues vertex v (at distance d) to emit windows into all its faces, as a
  // pseudo-source does, unless the bound prunes it.
  void queueEmission(int v, double d);
  bool offerTarget(double d, const Origin& origin);
  double lowerBoundTo(const Window& w) const;
  // The queue key: the lower bound less a small part (kTieBreak) of its
  // straight-line part, still a lower bound (so the stopping rule holds).
  // Every window crossing the straight line to the target has the same bound;
  // without the tie-break A* runs down that line first, and the pieces of one
  // cone that split at a flat vertex no longer meet while both are queued,
  // so they never merge (48 times more windows on a long flat strip).
  double orderKey(const Window& w, double lowerBound) const;
  void push(double key, int id);
  std::vector<SurfacePoint> trace() const;
  // Appends the path from window w's edge at abscissa x back to its emitter.
  void traceWindow(int w, double x, std::vector<SurfacePoint>& out) const;
  void traceEmitter(int emitter, std::vector<SurfacePoint>& out) const;
  SurfacePoint edgePoint(int edge, double x) const;

  const TriangleMesh& mesh_;
  // 0 not a pseudo-source; kSaddle an interior saddle with one closed fan;
  // kOtherPseudoSource at a boundary or cut edge, or where fans meet.
  static constexpr std::uint8_t kSaddle = 1, kOtherPseudoSource = 2;
  std::vector<std::uint8_t> pseudoSource_;
  std::vector<double> edgeLength_;
  // Per face f and edge slot k: the opposite corner in the frame of edge
  // faceEdge(f, k) (its first vertex at the origin, the face at y > 0).
  std::vector<std::array<double, 2>> apexInFrame_;
  bool prepared_ = false;

  // Per query.
  SurfacePoint source_, target_;
  Vec3 targetPosition_;
  int targetVertex_ = TriangleMesh::kNone;
  int targetEdge_ = TriangleMesh::kNone;
  double targetX_ = 0;                   // along targetEdge_, in length units
  std::array<int, 2> targetEnds_{};      // targetEdge_'s vertices (kNone: no target edge)
  std::vector<int> targetFaces_;         // faces whose closure holds the target
  double best_ = 0;                      // best path length to the target
  double pruneBound_ = 0;                // best_ less the certification margin
  Origin bestOrigin_;
  bool bestFound_ = false;               // best_ is a path of this search
  std::vector<Window> windows_;
  // Per edge, the first of its windows that propagate (a list through
  // Window::next), valid where edgeStamp_ equals generation_.
  std::vector<int> edgeHead_;
  std::vector<std::uint32_t> edgeStamp_;
  std::uint32_t generation_ = 0;
  std::vector<double> vertexDistance_;
  std::vector<double> emittedDistance_;  // distance a pseudo-source last emitted with
  std::vector<Origin> vertexOrigin_;
  std::vector<int> touched_;             // vertices to reset before the next query
  struct Event {
    double key;
    int id;  // >= 0 window, < 0 vertex -1 - id
    bool operator<(const Event& o) const { return key > o.key; }
  };
  std::vector<Event> heap_;
  std::size_t peakBytes_ = 0;
};

}  // namespace geodesic
