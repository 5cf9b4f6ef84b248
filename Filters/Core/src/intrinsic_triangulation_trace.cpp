// Tracing an intrinsic edge over the mesh (intrinsic_triangulation.h): its
// signpost at the tail, found from the nearest known one after flips, names
// a direction in one of the tail's mesh faces, and the straight line is
// followed across the mesh faces, unfolded one after the other, to the head.
#include <algorithm>
#include <cmath>
#include <limits>

#include "intrinsic_triangulation.h"

namespace geodesic {
namespace {

// A trace crossing a mesh edge this close to an end (relative to the edge)
// meets that vertex.
constexpr double kSnap = 1e-10;
// A trace arrives when it passes its end vertex within this (relative to the
// edge's length): the signposts of an edge made by a long chain of flips
// carry the rounding of every flip before it.
constexpr double kArrival = 1e-6;

double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

double IntrinsicTriangulation::signpostOf(int h) const {
  if (!std::isnan(he_[h].signpost)) return he_[h].signpost;
  // Counterclockwise around a vertex, ccw(g) follows g by g's corner; a fan's
  // ghost at its counterclockwise end is never flipped, so an open fan always
  // ends on a known signpost.
  double sum = 0;
  for (int g = h, guard = 0; guard < numHalfedges(); ++guard) {
    sum += cornerAngle(g);
    g = ccw(g);
    if (g == h) break;
    if (!std::isnan(he_[g].signpost)) {
      double angle = he_[g].signpost - sum;
      const double cone = cone_[he_[h].tail];
      if (cone > 0 && angle < 0) angle += cone;
      ++knownSignposts_[he_[h].tail];
      return he_[h].signpost = angle;
    }
    if (!hasFace(g)) break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

bool IntrinsicTriangulation::originalSector(int v, double angle, int& h, double& within) const {
  if (cone_[v] > 0) {
    angle = std::fmod(angle, cone_[v]);
    if (angle < 0) angle += cone_[v];
  }
  const int begin = outBegin_[v], end = begin + outCount_[v];
  for (int i = begin; i < end; ++i) {
    const int g = outPool_[i];
    const double start = outSignpost_[i];
    if (angle >= start && angle < start + originalCorner(g)) {
      h = g;
      within = angle - start;
      return true;
    }
  }
  if (cone_[v] > 0 && end > begin) {  // rounding past the end of a closed fan
    h = outPool_[end - 1];
    within = std::min(originalCorner(h), std::max(0.0, angle - outSignpost_[end - 1]));
    return true;
  }
  return false;
}

bool IntrinsicTriangulation::trace(int h, std::vector<SurfacePoint>& crossings) const {
  crossings.clear();
  if (original(h)) return true;
  const int p = he_[h].tail, q = head(h);
  const double length = he_[h].length;
  int g;
  double within;
  const double signpost = signpostOf(h);
  if (std::isnan(signpost) || !originalSector(p, signpost, g, within)) return false;
  // g's face (p, u, w), laid out with p at the origin and u on the x axis.
  const int g1 = originalNext(g), g2 = originalNext(g1);
  const double corner = originalCorner(g);
  constexpr double kAlong = 1e-12;
  if (within <= kAlong) return originalTail(g1) == q;  // along a mesh edge: to its end only
  if (corner - within <= kAlong) return originalTail(g2) == q;
  const double cx = std::cos(within), cy = std::sin(within);
  Point2 pu{originalLength(g), 0};
  const double pwLength = originalLength(g2);
  Point2 pw{pwLength * std::cos(corner), pwLength * std::sin(corner)};
  int e = g1;  // crossed from its tail (right of the ray) to its head (left)
  for (std::size_t guard = 0; guard <= he_.size(); ++guard) {
    const double ex = pw.x - pu.x, ey = pw.y - pu.y;
    const double denom = cross2(cx, cy, ex, ey);
    if (!(std::fabs(denom) > 0)) return false;
    const double s = -cross2(cx, cy, pu.x, pu.y) / denom;
    const double at = (pu.x + s * ex) * cx + (pu.y + s * ey) * cy;
    if (!(s > kSnap && s < 1 - kSnap)) return false;    // through a mesh vertex
    if (at > length * (1 + kArrival)) return false;     // went past q
    const int meshEdge = originalEdge(e);
    const int tailMesh = meshVertexOf_[originalTail(e)];
    crossings.push_back(
        SurfacePoint::onEdge(meshEdge, mesh_.edgeVertices(meshEdge)[0] == tailMesh ? s : 1 - s));
    const int te = twin(e);
    const int te1 = originalNext(te);
    if (te1 == TriangleMesh::kNone) return false;  // a ghost: out of the faces
    const int te2 = originalNext(te1);
    const int r = originalTail(te2);
    // r lies right of u -> w (in the face ahead).
    const double lur = originalLength(te1), lwr = originalLength(te2);
    const double len = std::sqrt(ex * ex + ey * ey);
    const Point2 rUp = layOut(len, lur, lwr);  // above u -> w: r is below, to its right
    const double ux = ex / len, uy = ey / len;
    const Point2 pr{pu.x + rUp.x * ux + rUp.y * uy, pu.y + rUp.x * uy - rUp.y * ux};
    const double side = cross2(cx, cy, pr.x, pr.y);
    if (r == q) {
      const double reach = pr.x * cx + pr.y * cy;
      if (std::fabs(side) <= kArrival * length && std::fabs(reach - length) <= kArrival * length) {
        return true;
      }
    }
    if (std::fabs(side) <= 1e-14 * length) return false;  // through a mesh vertex
    if (side > 0) {
      e = te1;  // u -> r
      pw = pr;
    } else {
      e = te2;  // r -> w
      pu = pr;
    }
  }
  return false;
}

}  // namespace geodesic
