// geodesic-compare: regression check of a path polyline against a baseline on
// the command line, with vtkGeodesicPathComparison (point count, total length,
// Hausdorff distance, the arrays of vtkSurfaceGeodesicPath). Prints the
// comparison's one-paragraph report; the exit status says pass or fail.
#include <vtkAlgorithm.h>
#include <vtkGeodesicPathComparison.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{

enum ExitCode
{
  Pass = 0,
  Differ = 1,     // the result does not match the baseline
  UsageError = 2, // bad command line
  ReadFailed = 3, // a file cannot be read
};

const char* const kUsage =
  R"(usage: geodesic-compare RESULT BASELINE [--length-tol T] [--hausdorff-tol T]
                        [--arc-length-tol T] [--point-count-tol N]
                        [--length-field] [--no-arrays] [-q]

Compares the path polyline RESULT with the baseline polyline BASELINE (.vtp
XML or .vtk legacy polydata, e.g. written by geodesic-path -o) and prints one
paragraph: PASS or FAIL, each check's measurement, and for a failed check by
how much and where along the path (arc length) the worst difference is.

  --length-tol T       largest relative difference of the total lengths
                       (default 1e-6)
  --hausdorff-tol T    largest distance between the polylines, both ways, in
                       the units of the points (default 1e-6)
  --arc-length-tol T   largest difference of the ArcLength arrays at
                       corresponding points (default 1e-6)
  --point-count-tol N  largest difference of the point counts (default 0)
  --length-field       compare the GeodesicLength field data instead of the
                       lengths recomputed from the points
  --no-arrays          do not compare the arrays of vtkSurfaceGeodesicPath
                       (ArcLength, ElementType, ElementId, ElementVertices,
                       ParametricCoordinates, GeodesicLength, ...)
  -q, --quiet          print nothing when the result matches
  -h, --help           show this help

Exit status: 0 match, 1 mismatch (the report says why), 2 usage error,
3 unreadable file.
)";

int Usage(const std::string& message)
{
  std::cerr << "geodesic-compare: " << message << "\n"
            << "Try 'geodesic-compare --help' for the usage.\n";
  return UsageError;
}

bool ParseDouble(const std::string& text, double& value)
{
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && errno == 0 && value >= 0.0;
}

bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Collects VTK's messages (of the readers and of their XML parser) instead
// of printing them, so that a read failure is reported once, cleanly.
class MessageCollector : public vtkOutputWindow
{
public:
  static MessageCollector* New();
  vtkTypeMacro(MessageCollector, vtkOutputWindow);
  void DisplayText(const char* text) override { this->Messages.push_back(Clean(text)); }
  std::vector<std::string> Messages;

private:
  // "ERROR: In file.cxx, line 12\nvtkXMLPolyDataReader (0x5555): message\n"
  // -> "vtkXMLPolyDataReader: message".
  static std::string Clean(const char* text)
  {
    std::string m = text ? text : "";
    if (m.find(": In ") != std::string::npos && m.find('\n') != std::string::npos)
    {
      m = m.substr(m.find('\n') + 1);
    }
    const std::size_t address = m.find(" (0x");
    const std::size_t close = m.find("): ");
    if (address != std::string::npos && close != std::string::npos && address < close)
    {
      m = m.substr(0, address) + ": " + m.substr(close + 3);
    }
    const std::size_t request = m.find(" for request: vtkInformation");
    if (request != std::string::npos)
    {
      m = m.substr(0, request); // not the dump of the pipeline request
    }
    while (!m.empty() && std::isspace(static_cast<unsigned char>(m.back())))
    {
      m.pop_back();
    }
    std::replace(m.begin(), m.end(), '\n', ' ');
    return m;
  }
};
vtkStandardNewMacro(MessageCollector);

// Reads a .vtp or .vtk polydata; on failure returns null and sets `error`.
vtkSmartPointer<vtkPolyData> Read(const std::string& path, std::string& error)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  const bool xml = EndsWith(path, ".vtp");
  if (xml)
  {
    auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    if (!r->CanReadFile(path.c_str()))
    {
      error = path + ": not a readable VTK XML PolyData file";
      return nullptr;
    }
    r->SetFileName(path.c_str());
    reader = r;
  }
  else if (EndsWith(path, ".vtk"))
  {
    auto r = vtkSmartPointer<vtkPolyDataReader>::New();
    r->SetFileName(path.c_str());
    reader = r;
  }
  else
  {
    error = path + ": unknown extension (use .vtp or .vtk)";
    return nullptr;
  }
  auto* collector = MessageCollector::SafeDownCast(vtkOutputWindow::GetInstance());
  const std::size_t before = collector ? collector->Messages.size() : 0;
  reader->Update();
  std::vector<std::string> errors;
  if (collector)
  {
    errors.assign(collector->Messages.begin() + before, collector->Messages.end());
  }
  auto* data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!errors.empty() || reader->GetErrorCode() != 0 || !data)
  {
    error = path + ": cannot be read";
    for (const std::string& e : errors)
    {
      error += "\n  " + e;
    }
    if (xml)
    {
      // The common cause on Debian 12 (VTK 9.2 with expat 2.5).
      error += "\n  (VTK 9.2 on Debian 12 cannot read .vtp files written in appended mode; write "
               "them with vtkXMLPolyDataWriter::SetDataModeToBinary())";
    }
    return nullptr;
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(data);
  return copy;
}

} // namespace

int main(int argc, char* argv[])
{
  std::vector<std::string> files;
  vtkNew<vtkGeodesicPathComparison> comparison;
  bool quiet = false;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    double value = 0.0;
    auto number = [&](bool integer) {
      if (i + 1 >= args.size() || !ParseDouble(args[i + 1], value) ||
        (integer && value != static_cast<double>(static_cast<int>(value))))
      {
        return false;
      }
      ++i;
      return true;
    };
    if (arg == "-h" || arg == "--help")
    {
      std::cout << kUsage;
      return Pass;
    }
    else if (arg == "--length-tol" || arg == "--hausdorff-tol" || arg == "--arc-length-tol")
    {
      if (!number(false))
      {
        return Usage(arg + " needs a number >= 0");
      }
      if (arg == "--length-tol")
      {
        comparison->SetLengthTolerance(value);
      }
      else if (arg == "--hausdorff-tol")
      {
        comparison->SetHausdorffTolerance(value);
      }
      else
      {
        comparison->SetArcLengthTolerance(value);
      }
    }
    else if (arg == "--point-count-tol")
    {
      if (!number(true))
      {
        return Usage(arg + " needs an integer >= 0");
      }
      comparison->SetPointCountTolerance(static_cast<int>(value));
    }
    else if (arg == "--length-field")
    {
      comparison->UseLengthFieldOn();
    }
    else if (arg == "--no-arrays")
    {
      comparison->CheckArraysOff();
    }
    else if (arg == "-q" || arg == "--quiet")
    {
      quiet = true;
    }
    else if (!arg.empty() && arg[0] == '-')
    {
      return Usage("unknown option '" + arg + "'");
    }
    else
    {
      files.push_back(arg);
    }
  }
  if (files.size() != 2)
  {
    return Usage("needs two files, RESULT and BASELINE (got " + std::to_string(files.size()) + ")");
  }

  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<MessageCollector> collector;
  vtkOutputWindow::SetInstance(collector);
  std::string error;
  auto result = Read(files[0], error);
  auto baseline = result ? Read(files[1], error) : nullptr;
  if (!result || !baseline)
  {
    std::cerr << "geodesic-compare: " << error << "\n";
    return ReadFailed;
  }
  const bool passed = comparison->Compare(result, baseline);
  if (!passed || !quiet)
  {
    std::cout << comparison->GetReport() << "\n";
  }
  return passed ? Pass : Differ;
}
