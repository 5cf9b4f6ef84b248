<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SurfaceGeodesicPath"
                 class="vtkSurfaceGeodesicPath"
                 label="Surface Geodesic Path">
      <Documentation
        short_help="Shortest path over a surface between picked points."
        long_help="Computes the shortest geodesic path over a triangulated surface through two or more points, certified globally shortest.">
        Computes the shortest path over the surface of the input through an
        ordered list of points, with the method of David Eberly, "Geodesics on
        Triangle Meshes" (2008): the shortest path along mesh edges is relaxed
        across the faces until no point on it can be bypassed, so the result
        runs straight through faces instead of zig-zagging along edges. With
        Global on (the default) an exact search then proves that no shorter
        path exists, or finds the one that is shorter (field data
        GloballyShortest is 1 when proven).
        The endpoints are, in order of precedence: the points of the optional
        Waypoints input; else the Waypoint Ids, if any are given; else the
        Start Point and End Point, when Use Coordinates is on (the default:
        drag their handles in the render view, or press P to put the active
        handle on the surface under the mouse); else the Start Vertex and End
        Vertex. Coordinates are projected to the closest point of the surface
        (on a face or an edge, not snapped to a vertex). By default the path
        runs between two far-apart points of the input's largest connected
        piece, so Apply shows a path at once.
        Polygons and triangle strips form the surface (polygons are
        triangulated on the fly; other datasets give their outer surface),
        coincident points (within Merge Tolerance) are welded (Merge
        Coincident Points), vertex and line cells are ignored. The
        first output (Path) is one polyline with the point arrays ArcLength, ElementType (0
        vertex, 1 edge, 2 face), ElementId, ElementVertices,
        ParametricCoordinates and vtkOriginalPointIds (the point id where the
        path is at a vertex, -1 elsewhere), and the field data GeodesicLength,
        InitialPathLength, Iterations, LocallyShortest and GloballyShortest;
        the second (Length Annotation) is the length as text for the view, the
        third (Endpoints) the waypoints as points. The mesh topology
        is built once per input, so moving an endpoint only re-runs the path
        query. In parallel (pvserver or pvbatch under MPI) the pieces of the
        surface are gathered to the first rank, which computes the path on
        the whole surface; point ids then refer to the gathered surface (the
        original ids when the pieces carry global point ids), so give the
        endpoints as coordinates there.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection" port_index="0">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkDataSet" />
        </DataTypeDomain>
        <Documentation>
          The surface: a polygonal mesh, whose polygons and triangle strips
          define the surface, or any other dataset (an unstructured grid,
          image data, ...), whose outer surface is used. Point and cell ids
          in the output refer to the input's points and cells.
        </Documentation>
      </InputProperty>

      <InputProperty name="Waypoints" command="SetInputConnection" port_index="1"
                     null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources" />
          <Group name="filters" />
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPointSet" />
        </DataTypeDomain>
        <Documentation>
          Optional. Any point set (a Line, a Poly Line Source, a Spline, an
          extracted selection, ...) whose points, in order, are the waypoints
          of the path. When set, it takes precedence over every other endpoint
          setting.
        </Documentation>
        <Hints>
          <Optional />
        </Hints>
      </InputProperty>

      <!-- Two far-apart points of the input's largest connected piece,
           computed by the filter from its input (information properties);
           the range domains of Start Point and End Point take them as their
           defaults. Each is (x, x, y, y, z, z): a range per component. -->
      <DoubleVectorProperty name="DefaultStartPointInfo" command="GetDefaultStartPointRange"
                            number_of_elements="6" information_only="1"
                            default_values="0 0 0 0 0 0">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The default start: a vertex at one end of the largest connected
          piece of the input, as (x, x, y, y, z, z).
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DefaultEndPointInfo" command="GetDefaultEndPointRange"
                            number_of_elements="6" information_only="1"
                            default_values="1 1 1 1 1 1">
        <SimpleDoubleInformationHelper />
        <Documentation>
          The default end: the vertex of the same piece farthest from the
          default start, as (x, x, y, y, z, z).
        </Documentation>
      </DoubleVectorProperty>

      <DoubleVectorProperty name="StartPoint" command="SetStartPoint"
                            number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" default_mode="min">
          <RequiredProperties>
            <Property name="DefaultStartPointInfo" function="RangeInfo" />
          </RequiredProperties>
        </DoubleRangeDomain>
        <Documentation>
          Start of the path (used when Use Coordinates is on). It is projected
          to the closest point of the surface (on a face or an edge, not
          snapped to a vertex). Drag its handle, or press P over the surface
          (Ctrl+P: the closest mesh point). The default and the End Point
          default are two far-apart points of the input's largest connected
          piece, so the first Apply shows a path even on a surface of several
          pieces.
        </Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="EndPoint" command="SetEndPoint"
                            number_of_elements="3" default_values="1 1 1">
        <DoubleRangeDomain name="range" default_mode="min">
          <RequiredProperties>
            <Property name="DefaultEndPointInfo" function="RangeInfo" />
          </RequiredProperties>
        </DoubleRangeDomain>
        <Documentation>
          End of the path (used when Use Coordinates is on), projected to the
          closest point of the surface like Start Point (default: a point of
          the input's largest piece far from the Start Point default).
        </Documentation>
      </DoubleVectorProperty>
      <!-- The handle widgets. The panel places a group where its first
           property is in this file, and Input (the first of all) goes to the
           last group that names it: End Point is declared before Start Point
           so that the panel shows Start Point, End Point, then the rest. -->
      <PropertyGroup label="End Point" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="EndPoint" />
        <Property function="Input" name="Input" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCoordinates" value="1" />
        </Hints>
      </PropertyGroup>
      <PropertyGroup label="Start Point" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="StartPoint" />
        <Property function="Input" name="Input" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCoordinates" value="1" />
        </Hints>
      </PropertyGroup>

      <IntVectorProperty name="UseCoordinates" command="SetUseCoordinates"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          When on (the default), the path runs from Start Point to End Point
          (coordinates, projected to the surface); when off, from Start Vertex
          to End Vertex (point ids of the input). Waypoint Ids and the
          Waypoints input, when given, take precedence over both.
        </Documentation>
      </IntVectorProperty>

      <IdTypeVectorProperty name="StartVertex" command="SetStartVertex"
                            number_of_elements="1" default_values="0">
        <Documentation>
          Point id of the input where the path starts, used when Use
          Coordinates is off and no Waypoint Ids are given. The point must
          belong to a polygon.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCoordinates" value="0" />
        </Hints>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="EndVertex" command="SetEndVertex"
                            number_of_elements="1" default_values="1">
        <Documentation>
          Point id of the input where the path ends, used when Use Coordinates
          is off and no Waypoint Ids are given.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCoordinates" value="0" />
        </Hints>
      </IdTypeVectorProperty>
      <IdTypeVectorProperty name="WaypointIds" command="AddWaypointId"
                            clean_command="RemoveAllWaypointIds" repeat_command="1"
                            number_of_elements_per_command="1" number_of_elements="0"
                            panel_visibility="advanced">
        <Documentation>
          Ordered point ids the path passes through (at least two). When given,
          they replace the Start/End Point and the Start/End Vertex settings;
          the Waypoints input, when connected, replaces them.
        </Documentation>
      </IdTypeVectorProperty>

      <IntVectorProperty name="Global" command="SetGlobal"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Return the globally shortest path over the surface, certified: an
          exact search (window propagation, bounded by the local geodesic)
          proves that no shorter path exists, and the field data
          GloballyShortest is then 1. Off: only the local geodesic nearest to
          the shortest edge path, several times faster but sometimes longer
          than the shortest path (around the other side of a hole or a bump).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MergeCoincidentPoints" command="SetMergeCoincidentPoints"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Weld points with equal coordinates (within Merge Tolerance) before
          the path is computed. Meshes from OBJ files with texture coordinates or normals
          (and many glTF and STL files) give every face corner its own point,
          so that no two faces are connected; welding joins them again. Turn
          it off only for a surface that is really cut along coincident
          points.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MergeTolerance" command="SetMergeTolerance"
                            number_of_elements="1" default_values="1e-10"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="enabled_state"
                                   property="MergeCoincidentPoints" value="1" />
        </Hints>
        <Documentation>
          With Merge Coincident Points, points closer than this fraction of
          the diagonal of the input's bounding box are welded too. The
          default, 1e-10, welds copies of a point that differ only by rounding
          (the poles of UV spheres made by other tools, fans split into copies
          of their centre), whose triangles would otherwise have no usable
          shape and cut the surface open. 0 welds exactly equal points only.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ShowLengthAnnotation" command="SetShowLengthAnnotation"
                         number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>
          Show the geodesic length (and whether the path is certified shortest)
          as text in the render view: the second output, Length Annotation.
        </Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ClosedLoop" command="SetClosedLoop"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Close the path: after the last waypoint, return to the first (a loop
          through all the waypoints).
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputInitialPath" command="SetOutputInitialPath"
                         number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>
          Output the initial shortest path along mesh edges instead of the
          geodesic, for comparison.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SplitLegs" command="SetSplitLegs"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <BooleanDomain name="bool" />
        <Documentation>
          Output one polyline cell per leg (between consecutive waypoints)
          instead of a single polyline.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" command="SetNumberOfThreads"
                         number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Threads that compute the legs of a path through several waypoints
          (or a closed loop) in parallel, one leg per thread at a time; with
          two threads or more per leg, each leg also searches and relaxes its
          two start paths at the same time. 0 (the default) uses all cores; 1 computes
          the legs one after the other on one thread and starts no other (the
          first query's search structure is built on it too). The path is the
          same whatever the number.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="MaximumIterations" command="SetMaximumIterations"
                         number_of_elements="1" default_values="10000"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" />
        <Documentation>
          Cap on the relaxation passes (each pass visits every point of the
          path). When it is reached, the path is output with a warning.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ConvergenceTolerance" command="SetConvergenceTolerance"
                            number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>
          Stop relaxing when a pass shortens the path by less than this
          fraction of its length. 0 (the default) relaxes until no point of
          the path can be bypassed, which gives the locally shortest path.
        </Documentation>
      </DoubleVectorProperty>

      <PropertyGroup label="Endpoints">
        <Property name="UseCoordinates" />
        <Property name="StartVertex" />
        <Property name="EndVertex" />
        <Property name="WaypointIds" />
      </PropertyGroup>
      <PropertyGroup label="Options">
        <Property name="Global" />
        <Property name="ShowLengthAnnotation" />
        <Property name="MergeCoincidentPoints" />
        <Property name="MergeTolerance" />
        <Property name="ClosedLoop" />
        <Property name="OutputInitialPath" />
        <Property name="SplitLegs" />
        <Property name="NumberOfThreads" />
        <Property name="MaximumIterations" />
        <Property name="ConvergenceTolerance" />
      </PropertyGroup>

      <OutputPort name="Path" index="0" />
      <OutputPort name="Length Annotation" index="1" />
      <OutputPort name="Endpoints" index="2" />

      <Hints>
        <!-- Keep the surface visible under the path. -->
        <Visibility replace_input="0" />
        <ShowInMenu category="Geodesics" />
        <!-- How the outputs look on the first Apply in a render view.
             Length Annotation (a one-row vtkTable of text): the proxy hints
             View (in the render view, not a new spreadsheet) and
             Representation (TextSourceRepresentation, as for the Text
             source).
             Path and Endpoints: ParaView 5.11 has no XML hint for a line
             width or a colour, so the plugin's auto-start behaviour
             pqSurfaceGeodesicPathDisplay (Plugin/pqSurfaceGeodesicPathDisplay.cxx)
             styles their new representations: the path solid orange-red, 4
             pixels wide, rendered as tubes over the surface; the endpoints
             blue spheres of 14 pixels. They stay ordinary representations
             that the user can change. -->
        <View type="RenderView" port="1" />
        <PipelineIcon name="GEOMETRY" port="1" />
        <Representation view="RenderView" type="TextSourceRepresentation" port="1" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
