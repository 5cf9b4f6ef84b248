/**
 * @class   vtkSurfaceGeodesicPath
 * @brief   Exact shortest geodesic path on a triangulated surface.
 *
 * Computes the shortest path over the surface of input port 0 (a vtkPolyData)
 * through an ordered list of waypoints, with the method of David Eberly,
 * "Geodesics on Triangle Meshes" (Geometric Tools, 2008): the shortest edge
 * path is relaxed across faces until no path vertex can be bypassed, so the
 * path runs through face interiors and crosses edges, not only along them.
 * In the global mode (the default) that local geodesic then bounds an exact
 * window propagation (Mitchell-Mount-Papadimitriou windows, filtered as in
 * Xin and Wang's ICH, pruned like A*) that returns the globally shortest
 * path and certifies it.
 * (The name avoids a clash with VTK's own vtkGeodesicPath, an edge-path
 * filter.)
 *
 * Input port 0: any vtkDataSet. Of a vtkPolyData, the polygons and triangle
 * strips define the surface; polygons with more than three points are
 * triangulated on the fly; vertex and line cells are ignored (with a
 * warning). Of any other dataset (an unstructured grid from a reader, image
 * data, ...) the outer surface is taken with vtkDataSetSurfaceFilter, and
 * point and cell ids still refer to the input's own points and cells. An
 * input without a surface is an error.
 *
 * Coincident points. Meshes read from OBJ files with texture coordinates or
 * normals, glTF and many STL pipelines are triangle soups: every face corner
 * is its own point and no two faces share a vertex. MergeCoincidentPoints (on
 * by default) welds points with equal coordinates (within MergeTolerance,
 * so copies that differ by rounding too) before the topology is built, so
 * the faces connect again. Ids in the output still
 * refer to the input's points and cells: on a face or an edge,
 * ElementVertices are the corners of the input cell ElementId as that cell
 * names them; a path point on a vertex gives the smallest id of its welded
 * group. Any id of a group may be given as an endpoint. Turn it off only for a
 * surface that really is slit along coincident points (the seam is then a
 * cut); a path that fails on such an input says when it looks like a soup.
 *
 * Endpoints. The first of these that is set wins:
 *  1. input port 1 (optional, any vtkPointSet, e.g. a line, a spline or a
 *     selection): its points, in order, are the waypoints;
 *  2. SetWaypoints()/AddWaypoint(): an ordered list of coordinates;
 *  3. SetWaypointIds()/AddWaypointId(): an ordered list of point ids;
 *  4. StartPoint and EndPoint, if UseCoordinates is on;
 *  5. StartVertex and EndVertex (point ids);
 *  6. when none of these is set (StartVertex and EndVertex both -1, the
 *     default): two far-apart vertices of the largest connected piece (by
 *     area), GetDefaultStartPoint() and GetDefaultEndPoint().
 * Coordinates (1, 2, 4) are projected to the closest point of the surface
 * (on a face or an edge; they are not snapped to the nearest vertex). At
 * least two waypoints are needed; one that is the same surface point as the
 * one before it is skipped, and when all are one point (StartVertex ==
 * EndVertex) the path is that point: one point, GeodesicLength 0, certified.
 *
 * Output: one vtkPolyLine (one per leg with SplitLegs), double-precision
 * points, and
 *  - point data `ArcLength` (distance along the path from its start),
 *    `ElementType` (0 vertex, 1 edge, 2 face: the mesh element the point lies
 *    in), `ElementId` (the point id of a vertex, or the input cell id of the
 *    face or of a face containing the edge), `ElementVertices` (3 point ids
 *    of that vertex, edge or triangle, -1 when unused) and
 *    `ParametricCoordinates` (the weights of `ElementVertices`: the point is
 *    sum_i w_i x(ElementVertices_i)) and `vtkOriginalPointIds` (the point id
 *    where the path point is a vertex, -1 elsewhere; PyVista's name);
 *  - field data `GeodesicLength`, `InitialPathLength` (the initial shortest
 *    edge path), `Iterations` (relaxation passes), `LocallyShortest` (1
 *    when every interior path vertex passed the locally-shortest test and
 *    the path passes no non-manifold edge, where the input's surface might
 *    let it slide across: docs/input-surfaces.md) and
 *    `GloballyShortest` (1 when the global mode certified every leg as the
 *    shortest path between its ends; see SetGlobal()).
 *
 * Output port 1: a vtkTable with one row and the string column `Text`, the
 * annotation for a render view ("Geodesic length: 0.701501 (certified
 * globally shortest)", or why there is no path); empty with
 * ShowLengthAnnotation off.
 * ParaView shows it as text in the view (TextSourceRepresentation).
 *
 * Output port 2: the waypoints where the path starts, turns and ends, one
 * vertex cell each with the point array `WaypointIndex` (markers).
 *
 * Threads. The legs of a path through several waypoints (or a closed loop)
 * are independent, so they are computed in parallel, on NumberOfThreads
 * threads (default 0: all cores); the output is the same, to the last bit,
 * whatever the thread count. With two threads or more per leg, each leg also
 * searches and relaxes its two start paths at the same time
 * (GeodesicOptions::legThreads),
 * so a path of one leg uses two cores.
 *
 * The mesh topology is built once and reused while only the endpoints or the
 * options change; a new input modification time rebuilds it
 * (GetTopologyBuildCount() counts the builds).
 *
 * Parallel. When the pipeline asks each rank of the global
 * vtkMultiProcessController (more than one process) for its own piece, as
 * ParaView does in pvbatch or pvserver under MPI, the surface arrives split
 * across the ranks. The filter then gathers every rank's piece (and the
 * points of input port 1) to rank 0, merges the points the pieces share (by
 * global point ids, else vtkOriginalPointIds, else equal coordinates) so
 * that the path can cross piece boundaries, computes the path there and
 * outputs it on rank 0; the other ranks output an empty polydata. Vertex ids
 * (StartVertex, EndVertex, WaypointIds) and the output's ElementId and
 * ElementVertices then refer to the gathered surface, whose point ids are
 * those of the original surface only when the pieces carry ids that number
 * its points 0..N-1 (as D3's global ids do); coordinates are the robust way
 * to give endpoints in parallel. A serial Update() on one rank of an MPI
 * program (one piece requested) does not communicate.
 *
 * On bad input (no surface, an id out of range, a non-finite coordinate,
 * waypoints on different connected components, ...) the filter reports the
 * problem with vtkErrorMacro and produces an empty but valid output (an
 * empty vtkPoints and empty line cells, as vtkDijkstraGraphGeodesicPath
 * leaves it, never null points); the pipeline keeps running.
 */
#ifndef vtkSurfaceGeodesicPath_h
#define vtkSurfaceGeodesicPath_h

#include "SurfaceGeodesicsFiltersModule.h"  // for the export macro
#include "vtkPolyDataAlgorithm.h"

class vtkDataSet;
class vtkIdList;
class vtkPoints;
class vtkPolyData;
class vtkTable;

class SURFACEGEODESICSFILTERS_EXPORT vtkSurfaceGeodesicPath : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfaceGeodesicPath* New();
  vtkTypeMacro(vtkSurfaceGeodesicPath, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Start and end point ids (lowest precedence). Default -1: unset.
   */
  vtkSetMacro(StartVertex, vtkIdType);
  vtkGetMacro(StartVertex, vtkIdType);
  vtkSetMacro(EndVertex, vtkIdType);
  vtkGetMacro(EndVertex, vtkIdType);
  ///@}

  ///@{
  /**
   * Ordered waypoint ids; used when it holds at least one id and neither
   * input port 1 nor Waypoints is set. Changes to the list are seen by the
   * filter (its MTime counts).
   */
  void SetWaypointIds(vtkIdList* ids);
  vtkIdList* GetWaypointIds();
  void AddWaypointId(vtkIdType id);
  void RemoveAllWaypointIds();
  ///@}

  ///@{
  /**
   * Start and end coordinates, projected to the surface; used instead of
   * StartVertex/EndVertex when UseCoordinates is on (default off).
   */
  vtkSetVector3Macro(StartPoint, double);
  vtkGetVector3Macro(StartPoint, double);
  vtkSetVector3Macro(EndPoint, double);
  vtkGetVector3Macro(EndPoint, double);
  vtkSetMacro(UseCoordinates, bool);
  vtkGetMacro(UseCoordinates, bool);
  vtkBooleanMacro(UseCoordinates, bool);
  ///@}

  ///@{
  /**
   * Ordered waypoint coordinates, projected to the surface; used when it
   * holds at least one point and input port 1 is not connected.
   */
  void SetWaypoints(vtkPoints* points);
  vtkPoints* GetWaypoints();
  void AddWaypoint(double x, double y, double z);
  void RemoveAllWaypoints();
  ///@}

  ///@{
  /**
   * Optional input port 1: a vtkPointSet whose points are the waypoints
   * (highest precedence).
   */
  void SetWaypointsConnection(vtkAlgorithmOutput* output);
  void SetWaypointsData(vtkDataObject* data);
  ///@}

  ///@{
  /**
   * Close the path: after the last waypoint, return to the first. Default off.
   */
  vtkSetMacro(ClosedLoop, bool);
  vtkGetMacro(ClosedLoop, bool);
  vtkBooleanMacro(ClosedLoop, bool);
  ///@}

  ///@{
  /**
   * Global mode (default on): every leg is the globally shortest path over
   * the surface, found by an exact window propagation that the locally
   * shortest path bounds, and certified: the field data `GloballyShortest`
   * is 1 when the search proved that no surface path between the leg's ends
   * is shorter (to 1e-9 relative, i.e. rounding). When the proof cannot be
   * completed (the search's window limit, a cancelled run) the path is the
   * best one found, GloballyShortest is 0 and a warning says why.
   * GlobalOff(): the local geodesic of Eberly's relaxation only, several
   * times faster; it is often but not always the shortest (it is the
   * geodesic nearest to the shortest edge path).
   */
  vtkSetMacro(Global, bool);
  vtkGetMacro(Global, bool);
  vtkBooleanMacro(Global, bool);
  ///@}

  ///@{
  /**
   * Cap on the relaxation passes (each visits every path point). Default 10000.
   */
  vtkSetClampMacro(MaximumIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /**
   * Stop when a pass shortens the path by less than this fraction of its
   * length. Default 0: relax until no path vertex can be bypassed.
   */
  vtkSetClampMacro(ConvergenceTolerance, double, 0.0, 1.0);
  vtkGetMacro(ConvergenceTolerance, double);
  ///@}

  ///@{
  /**
   * Output the initial shortest edge path instead of the geodesic (for
   * comparison). Default off.
   */
  vtkSetMacro(OutputInitialPath, bool);
  vtkGetMacro(OutputInitialPath, bool);
  vtkBooleanMacro(OutputInitialPath, bool);
  ///@}

  ///@{
  /**
   * One polyline cell per leg (between consecutive waypoints) instead of a
   * single cell for the whole path. Default off.
   */
  vtkSetMacro(SplitLegs, bool);
  vtkGetMacro(SplitLegs, bool);
  vtkBooleanMacro(SplitLegs, bool);
  ///@}

  ///@{
  /**
   * Threads that compute the legs of a path with several legs (waypoints or
   * a closed loop), each leg on one thread: 0 (the default) uses all cores
   * (std::thread::hardware_concurrency()), 1 computes every leg on the
   * calling thread and starts no thread (the search graph built on the first
   * query, whose landmarks otherwise take a second core, is built there
   * too). The output does not depend on it. Each thread keeps its own
   * scratch memory until the input changes (in the global mode up to a few
   * hundred bytes per triangle: about 0.4 GB on a 1M-triangle mesh), so
   * limit it on large meshes when memory is short.
   */
  vtkSetClampMacro(NumberOfThreads, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /**
   * Weld points with equal coordinates (within MergeTolerance) before
   * building the topology, so that triangle soups (every face corner its own
   * point) become connected surfaces. Default on; off keeps coincident points
   * apart (seams are cuts).
   */
  vtkSetMacro(MergeCoincidentPoints, bool);
  vtkGetMacro(MergeCoincidentPoints, bool);
  vtkBooleanMacro(MergeCoincidentPoints, bool);
  ///@}

  ///@{
  /**
   * With MergeCoincidentPoints, points closer than this fraction of the
   * diagonal of the input's bounding box are welded too (as
   * vtkCleanPolyData's Tolerance). The default, 1e-10, welds copies of a
   * point that differ only by rounding (the poles of UV spheres made by other
   * tools, one copy per meridian; fans split into copies of their centre),
   * whose triangles would otherwise be needles with no usable shape that cut
   * the surface open; distinct points of a real mesh are far apart at this
   * scale. 0 welds exactly equal points only. Lengths change by at most the
   * tolerance for each welded point a path passes.
   */
  vtkSetClampMacro(MergeTolerance, double, 0.0, 1.0);
  vtkGetMacro(MergeTolerance, double);
  ///@}

  ///@{
  /**
   * Fill output port 1 with the text annotation of the path's length.
   * Default on; off leaves the text empty.
   */
  vtkSetMacro(ShowLengthAnnotation, bool);
  vtkGetMacro(ShowLengthAnnotation, bool);
  vtkBooleanMacro(ShowLengthAnnotation, bool);
  ///@}

  /**
   * The annotation table of output port 1.
   */
  vtkTable* GetAnnotationOutput();

  /**
   * The waypoint markers of output port 2.
   */
  vtkPolyData* GetWaypointMarkersOutput();

  ///@{
  /**
   * The default endpoints for the current data of input port 0: the
   * coordinates of two far-apart vertices of its largest connected piece
   * (used when no endpoint is set; ParaView initialises Start Point and End
   * Point with them). (0, 0, 0) and (1, 1, 1) while there is no input data or
   * no surface in it. Builds the topology if needed (RequestData reuses it).
   */
  double* GetDefaultStartPoint() VTK_SIZEHINT(3);
  double* GetDefaultEndPoint() VTK_SIZEHINT(3);
  ///@}

  ///@{
  /**
   * The same points as (x, x, y, y, z, z): one degenerate range per
   * component, the form of ParaView's range domains (the plugin's Start
   * Point and End Point take their defaults from them).
   */
  double* GetDefaultStartPointRange() VTK_SIZEHINT(6);
  double* GetDefaultEndPointRange() VTK_SIZEHINT(6);
  ///@}

  /**
   * How many times the mesh topology was built (it is rebuilt only when the
   * input's modification time changes).
   */
  vtkGetMacro(TopologyBuildCount, int);

  /**
   * Where the last run took its waypoints from: 1 input port 1, 2 Waypoints,
   * 3 WaypointIds, 4 StartPoint/EndPoint, 5 StartVertex/EndVertex, 6 the
   * default endpoints, 0 none (error before the endpoints were read).
   */
  vtkGetMacro(EndpointSource, int);

  /**
   * Includes the modification times of the waypoint lists.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkSurfaceGeodesicPath();
  ~vtkSurfaceGeodesicPath() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkIdType StartVertex = -1;
  vtkIdType EndVertex = -1;
  double StartPoint[3] = { 0.0, 0.0, 0.0 };
  double EndPoint[3] = { 0.0, 0.0, 0.0 };
  bool UseCoordinates = false;
  bool ClosedLoop = false;
  bool Global = true;
  int MaximumIterations = 10000;
  double ConvergenceTolerance = 0.0;
  bool OutputInitialPath = false;
  bool SplitLegs = false;
  int NumberOfThreads = 0;
  bool MergeCoincidentPoints = true;
  double MergeTolerance = 1e-10; // geodesic::kDefaultMergeTolerance
  bool ShowLengthAnnotation = true;
  double DefaultStartPoint[3] = { 0.0, 0.0, 0.0 };
  double DefaultEndPoint[3] = { 1.0, 1.0, 1.0 };
  double DefaultStartPointRange[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  double DefaultEndPointRange[6] = { 1.0, 1.0, 1.0, 1.0, 1.0, 1.0 };
  int TopologyBuildCount = 0;
  int EndpointSource = 0;

private:
  vtkSurfaceGeodesicPath(const vtkSurfaceGeodesicPath&) = delete;
  void operator=(const vtkSurfaceGeodesicPath&) = delete;

  // Rebuilds the topology cache for `input` if needed (counting builds and
  // reporting warnings); returns false when it has no usable surface.
  bool UpdateTopology(vtkDataSet* input);
  // Computes DefaultStartPoint and DefaultEndPoint from input port 0.
  void UpdateDefaultEndpoints();

  // Core mesh, solver and waypoint lists; keeps core types out of this header.
  struct vtkInternals;
  vtkInternals* Internals;
};

#endif
