// Where two windows on the same edge beat each other, and the trimming that
// keeps only the smaller distance (the window intersection step of
// Mitchell-Mount-Papadimitriou as implemented by Surazhsky, Surazhsky,
// Kirsanov, Gortler and Hoppe, "Fast exact and approximate geodesics on
// meshes", SIGGRAPH 2005, Section 3.3).
//
// A window's distance at abscissa x of its edge is sigma + |(x, 0) - (sx, sy)|.
// Where window B's distance is below window A's, no shortest path crosses the
// edge there through A: the path through B to that point, then on along A's
// ray, is shorter (it bends there, or B's source is on the other side of the
// edge, and either way it is strictly longer than some other path, so A's
// ray is not the shortest one beyond). This holds whichever side of the edge
// the two sources lie on. Windows are single intervals, so only the beaten
// ends are cut; a window beaten only in its middle stays whole (correct,
// merely redundant).
#pragma once

namespace geodesic {

struct EdgeDistance {
  double sx, sy, sigma;
  double at(double x) const;
};

// Trims the ends of [a0, a1] (the newcomer, A) and of [b0, b1] (B) where the
// other window's distance is smaller on their overlap. Ties, to rounding, go
// to B (the window already there): identical windows are dropped. After the
// call a0 > a1 (or b0 > b1) means the window is beaten everywhere.
void resolveOverlap(const EdgeDistance& a, double& a0, double& a1, const EdgeDistance& b,
                    double& b0, double& b1);

}  // namespace geodesic
