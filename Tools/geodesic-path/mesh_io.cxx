// Mesh and path files for the geodesic-path command-line tool (see mesh_io.h).
#include "mesh_io.h"

#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkObjectFactory.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLReader.h>
#include <vtkStaticPointLocator.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace geodesic_path
{

namespace
{

// "ERROR: In file.cxx, line 12\nvtkXMLPolyDataReader (0x5555): message\n\n"
// -> "vtkXMLPolyDataReader: message".
std::string CleanMessage(const char* text)
{
  std::string message = text ? text : "";
  if (message.rfind("ERROR: In ", 0) == 0 || message.rfind("Warning: In ", 0) == 0 ||
    message.rfind("Generic Warning: In ", 0) == 0)
  {
    const std::size_t eol = message.find('\n');
    message = eol == std::string::npos ? "" : message.substr(eol + 1);
  }
  const std::size_t address = message.find(" (0x");
  const std::size_t close = message.find("): ");
  if (address != std::string::npos && close != std::string::npos && address < close)
  {
    message = message.substr(0, address) + ": " + message.substr(close + 3);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  std::replace(message.begin(), message.end(), '\n', ' ');
  return message;
}

// The executive's echo of a reader failure carries no information of its own.
bool IsPipelineEcho(const std::string& message)
{
  return message.find("returned failure for request") != std::string::npos;
}

// The `v` lines of an .obj file, in order.
std::vector<std::array<double, 3>> ObjVertices(const std::string& path)
{
  std::vector<std::array<double, 3>> vertices;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
  {
    if (line.size() > 2 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t'))
    {
      std::istringstream fields(line.substr(2));
      std::array<double, 3> x{ 0.0, 0.0, 0.0 };
      fields >> x[0] >> x[1] >> x[2];
      vertices.push_back(x);
    }
  }
  return vertices;
}

// VTK 9.2's vtkOBJReader gives every face corner its own point when the file
// has texture coordinates or normals, which cuts the surface into separate
// triangles. Merge coincident points again and keep the map between the
// file's vertex indices and the merged ids, so that --ids mean file vertices.
vtkSmartPointer<vtkAlgorithm> MergeObjCorners(
  vtkAlgorithm* reader, const std::string& path, MeshSource& mesh)
{
  const std::vector<std::array<double, 3>> vertices = ObjVertices(path);
  auto* read = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (vertices.empty() || !read ||
    read->GetNumberOfPoints() == static_cast<vtkIdType>(vertices.size()))
  {
    return reader; // not split: the reader keeps the order of the `v` lines
  }
  vtkNew<vtkCleanPolyData> merge;
  merge->SetInputConnection(reader->GetOutputPort());
  merge->SetTolerance(0.0); // exact coincidences only
  merge->PointMergingOn();
  merge->ConvertPolysToLinesOff();
  merge->ConvertLinesToPointsOff();
  merge->ConvertStripsToPolysOff();
  merge->Update();
  vtkPolyData* merged = merge->GetOutput();

  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(merged);
  locator->BuildLocator();
  const double* b = merged->GetBounds();
  const double diagonal =
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  // The reader stores single-precision points: allow their rounding.
  const double tolerance = 1e-6 * (1.0 + diagonal);
  mesh.FileToMesh.assign(vertices.size(), -1);
  mesh.MeshToFile.assign(merged->GetNumberOfPoints(), -1);
  for (std::size_t k = 0; k < vertices.size(); ++k)
  {
    double dist2 = 0.0;
    const vtkIdType id = locator->FindClosestPointWithinRadius(
      tolerance, const_cast<double*>(vertices[k].data()), dist2);
    if (id >= 0)
    {
      mesh.FileToMesh[k] = id;
      if (mesh.MeshToFile[id] < 0)
      {
        mesh.MeshToFile[id] = static_cast<vtkIdType>(k);
      }
    }
  }
  return merge;
}

} // namespace

vtkStandardNewMacro(MessageCollector);

MessageCollector* MessageCollector::Install()
{
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  MessageCollector* collector = MessageCollector::New();
  vtkOutputWindow::SetInstance(collector);
  collector->Delete(); // the output window singleton holds the reference
  return collector;
}

void MessageCollector::DisplayText(const char* text)
{
  this->Warnings.push_back(CleanMessage(text));
}

void MessageCollector::DisplayErrorText(const char* text)
{
  const std::string message = CleanMessage(text);
  if (!IsPipelineEcho(message))
  {
    this->Errors.push_back(message);
  }
}

void MessageCollector::DisplayWarningText(const char* text)
{
  this->Warnings.push_back(CleanMessage(text));
}

void MessageCollector::DisplayGenericWarningText(const char* text)
{
  this->Warnings.push_back(CleanMessage(text));
}

std::string Extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return "";
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool IsMeshExtension(const std::string& extension)
{
  return extension == ".vtp" || extension == ".vtk" || extension == ".stl" ||
    extension == ".obj" || extension == ".ply";
}

bool ReadMesh(const std::string& path, MeshSource& mesh, std::string& error)
{
  const std::string extension = Extension(path);
  if (!IsMeshExtension(extension))
  {
    error = "cannot read '" + path + "': unknown extension '" + extension +
      "' (use .vtp, .vtk, .stl, .obj or .ply)";
    return false;
  }
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe)
    {
      error = "cannot open '" + path + "': " + std::strerror(errno);
      return false;
    }
  }

  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else if (extension == ".vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(path.c_str());
    if (!legacy->IsFilePolyData())
    {
      error = "cannot read '" + path + "': not a legacy VTK file holding POLYDATA";
      return false;
    }
    reader = legacy;
  }
  else if (extension == ".stl")
  {
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(path.c_str());
    stl->MergingOn(); // STL repeats the corners of every triangle
    reader = stl;
  }
  else if (extension == ".obj")
  {
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(path.c_str());
    reader = obj;
  }
  else
  {
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(path.c_str());
    reader = ply;
  }

  auto* messages = MessageCollector::SafeDownCast(vtkOutputWindow::GetInstance());
  const std::size_t errorsBefore = messages ? messages->Errors.size() : 0;
  reader->Update();
  auto* surface = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  const bool reported = messages && messages->Errors.size() > errorsBefore;
  if (reported || !surface || surface->GetNumberOfPoints() == 0)
  {
    error = "cannot read a surface from '" + path + "'";
    if (reported)
    {
      error += ": " + messages->Errors.back();
      messages->Errors.resize(errorsBefore); // reported here, once
    }
    else
    {
      error += ": the file has no points";
    }
    return false;
  }
  mesh.Output = extension == ".obj" ? MergeObjCorners(reader, path, mesh) : reader;
  return true;
}

void MapVertexIdsToFile(vtkPolyData* path, const std::vector<vtkIdType>& meshToFile)
{
  vtkPointData* pd = path->GetPointData();
  vtkDataArray* vertices = pd->GetArray("ElementVertices");
  vtkDataArray* type = pd->GetArray("ElementType");
  vtkDataArray* id = pd->GetArray("ElementId");
  auto toFile = [&meshToFile](double value) {
    const auto v = static_cast<vtkIdType>(value);
    return v >= 0 && v < static_cast<vtkIdType>(meshToFile.size()) ? meshToFile[v] : v;
  };
  for (vtkIdType i = 0; vertices && i < vertices->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < vertices->GetNumberOfComponents(); ++c)
    {
      vertices->SetComponent(i, c, static_cast<double>(toFile(vertices->GetComponent(i, c))));
    }
    if (type && id && type->GetComponent(i, 0) == 0)
    {
      id->SetComponent(i, 0, static_cast<double>(toFile(id->GetComponent(i, 0))));
    }
  }
}

bool WritePath(vtkPolyData* path, const std::string& fileName, std::string& error)
{
  const std::string extension = Extension(fileName);
  auto* messages = MessageCollector::SafeDownCast(vtkOutputWindow::GetInstance());
  const std::size_t errorsBefore = messages ? messages->Errors.size() : 0;
  // Write() returns 1 even when the file cannot be opened: check the error
  // code and the messages too.
  bool ok = false;
  if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(fileName.c_str());
    writer->SetInputData(path);
    // Inline base64: Debian 12's expat makes VTK 9.2's XML reader reject
    // appended data beyond a few kilobytes (VTK issue 19258).
    writer->SetDataModeToBinary();
    ok = writer->Write() == 1 && writer->GetErrorCode() == vtkErrorCode::NoError;
  }
  else if (extension == ".vtk")
  {
    vtkNew<vtkPolyDataWriter> writer;
    writer->SetFileName(fileName.c_str());
    writer->SetInputData(path);
    writer->SetFileTypeToBinary();
    ok = writer->Write() == 1 && writer->GetErrorCode() == vtkErrorCode::NoError;
  }
  else
  {
    error = "cannot write '" + fileName + "': use a .vtp or .vtk file name";
    return false;
  }
  const bool reported = messages && messages->Errors.size() > errorsBefore;
  if (!ok || reported)
  {
    error = "cannot write '" + fileName + "'";
    if (reported)
    {
      error += ": " + messages->Errors[errorsBefore];
      messages->Errors.resize(errorsBefore); // reported here, once
    }
    return false;
  }
  return true;
}

} // namespace geodesic_path
