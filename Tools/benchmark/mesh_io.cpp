#include "mesh_io.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace geodesic {
namespace bench {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

bool readWholeFile(const std::string& path, std::string& text, std::string& error) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    error = "cannot open " + path + ": " + std::strerror(errno);
    return false;
  }
  std::fseek(f.get(), 0, SEEK_END);
  const long size = std::ftell(f.get());
  std::fseek(f.get(), 0, SEEK_SET);
  if (size < 0) {
    error = "cannot determine the size of " + path;
    return false;
  }
  text.resize(static_cast<std::size_t>(size));
  if (size > 0 && std::fread(&text[0], 1, text.size(), f.get()) != text.size()) {
    error = "cannot read " + path;
    return false;
  }
  return true;
}

const char* skipBlanks(const char* p, const char* end) {
  while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
  return p;
}

}  // namespace

bool readObj(const std::string& path, std::vector<double>& points,
             std::vector<std::int64_t>& triangles, std::string& error) {
  std::string text;
  if (!readWholeFile(path, text, error)) return false;
  points.clear();
  triangles.clear();
  // strtod stops at the terminating NUL of std::string's buffer.
  const char* p = text.c_str();
  const char* end = p + text.size();
  std::vector<std::int64_t> polygon;
  std::size_t lineNumber = 0;
  while (p < end) {
    const char* lineEnd = static_cast<const char*>(std::memchr(p, '\n', end - p));
    if (!lineEnd) lineEnd = end;
    ++lineNumber;
    p = skipBlanks(p, lineEnd);
    if (lineEnd - p >= 2 && p[0] == 'v' && (p[1] == ' ' || p[1] == '\t')) {
      const char* q = p + 2;
      for (int k = 0; k < 3; ++k) {
        char* next = nullptr;
        const double value = std::strtod(q, &next);
        if (next == q || next > lineEnd) {
          error = path + ":" + std::to_string(lineNumber) + ": a vertex needs 3 coordinates";
          return false;
        }
        points.push_back(value);
        q = next;
      }
    } else if (lineEnd - p >= 2 && p[0] == 'f' && (p[1] == ' ' || p[1] == '\t')) {
      polygon.clear();
      const char* q = p + 2;
      while (true) {
        q = skipBlanks(q, lineEnd);
        if (q >= lineEnd) break;
        char* next = nullptr;
        const long long index = std::strtoll(q, &next, 10);
        if (next == q || index == 0) {
          error = path + ":" + std::to_string(lineNumber) + ": bad face index";
          return false;
        }
        const std::int64_t numPoints = static_cast<std::int64_t>(points.size() / 3);
        polygon.push_back(index > 0 ? index - 1 : numPoints + index);
        q = next;
        while (q < lineEnd && *q != ' ' && *q != '\t' && *q != '\r') ++q;  // "/vt/vn"
      }
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
        triangles.insert(triangles.end(), {polygon[0], polygon[k], polygon[k + 1]});
      }
    }
    p = lineEnd + 1;
  }
  return true;
}

bool writeObj(const std::string& path, const std::vector<double>& points,
              const std::vector<std::int64_t>& triangles, std::string& error) {
  File f(std::fopen(path.c_str(), "wb"));
  if (!f) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  for (std::size_t i = 0; i + 2 < points.size(); i += 3) {
    std::fprintf(f.get(), "v %.17g %.17g %.17g\n", points[i], points[i + 1], points[i + 2]);
  }
  for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
    std::fprintf(f.get(), "f %lld %lld %lld\n", static_cast<long long>(triangles[i] + 1),
                 static_cast<long long>(triangles[i + 1] + 1),
                 static_cast<long long>(triangles[i + 2] + 1));
  }
  if (std::fflush(f.get()) != 0 || std::ferror(f.get())) {
    error = "error while writing " + path;
    return false;
  }
  return true;
}

}  // namespace bench
}  // namespace geodesic
