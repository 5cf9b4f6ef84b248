// Mesh and path files for the geodesic-path command-line tool (see mesh_io.h).
#include "mesh_io.h"

#include "mesh_parsers.h"

#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkPolyDataWriter.h>
#include <vtkTrivialProducer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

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

  // OBJ, PLY and STL come from other tools and are read by the tool's own
  // strict readers (double precision, every count and index checked); the
  // VTK formats by VTK's readers.
  if (extension == ".obj" || extension == ".ply" || extension == ".stl")
  {
    std::string reason;
    vtkSmartPointer<vtkPolyData> surface = extension == ".obj" ? ReadObj(path, reason)
      : extension == ".ply"                                    ? ReadPly(path, reason)
                                                               : ReadStl(path, reason);
    if (!surface)
    {
      error = "cannot read a surface from '" + path + "': " + reason;
      return false;
    }
    vtkNew<vtkTrivialProducer> producer;
    producer->SetOutput(surface);
    mesh.Output = producer;
    return true;
  }

  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    xml->SetFileName(path.c_str());
    reader = xml;
  }
  else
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
  mesh.Output = reader;
  return true;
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
