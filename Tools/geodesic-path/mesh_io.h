// Mesh and path files for the geodesic-path command-line tool: the reader
// chosen by extension (.vtp .vtk by VTK, .stl .obj .ply by mesh_parsers.h),
// the writer of the path
// (.vtp .vtk), and VTK error/warning messages turned into plain text.
#ifndef geodesic_path_mesh_io_h
#define geodesic_path_mesh_io_h

#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkPolyData;

namespace geodesic_path
{

// The process-wide VTK output window of the tool: collects VTK's error and
// warning messages (of readers, XML parsers, the filter, ...) as one clean
// line each, so that the tool prints them in its own format instead of VTK's
// multi-line log records.
class MessageCollector : public vtkOutputWindow
{
public:
  static MessageCollector* New();
  vtkTypeMacro(MessageCollector, vtkOutputWindow);

  // Makes a collector the output window and silences VTK's stderr logger.
  static MessageCollector* Install();

  void DisplayText(const char* text) override;
  void DisplayErrorText(const char* text) override;
  void DisplayWarningText(const char* text) override;
  void DisplayGenericWarningText(const char* text) override;
  void DisplayDebugText(const char*) override {}

  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

// A surface read from a file, as the last stage of an updated pipeline (a
// VTK reader, or a producer of what the tool's own OBJ/PLY/STL readers read).
// Point ids are the file's: for .obj its `v` lines, for .ply its vertex
// element, for .stl the corners in order of first appearance.
struct MeshSource
{
  vtkSmartPointer<vtkAlgorithm> Output;
};

// True when `extension` (as returned by Extension()) is one the tool reads.
bool IsMeshExtension(const std::string& extension);

// Lower-case extension of `path` with its dot (".vtp"), or "".
std::string Extension(const std::string& path);

// Reads `path`; on failure returns false with a one-line reason in `error`.
bool ReadMesh(const std::string& path, MeshSource& mesh, std::string& error);

// Writes `path` as .vtp (XML) or .vtk (legacy), chosen by extension.
bool WritePath(vtkPolyData* path, const std::string& fileName, std::string& error);

} // namespace geodesic_path

#endif
