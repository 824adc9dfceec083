#include "robot_files.h"

#include <expat.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "kleg/core/input/error.h"
#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"
#include "kleg/core/input/package_uri.h"
#include "kleg/core/input/sha256.h"

#ifndef KLEG_CMEEL_SHARE
#define KLEG_CMEEL_SHARE ""
#endif

namespace kleg::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFileScheme = "file://";

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

/// A mesh named in a link's <visual>: the filename as written and its line.
struct VisualMesh {
  std::string name;
  int line = 0;
};

/// Expat's state while it reads a URDF: the open elements' names, and the
/// meshes under robot/link/visual/geometry.
struct UrdfScan {
  XML_Parser parser = nullptr;
  std::vector<std::string> open;
  std::vector<VisualMesh> meshes;
};

void XMLCALL startElement(void* data, const XML_Char* name, const XML_Char** attributes) {
  auto& scan = *static_cast<UrdfScan*>(data);
  const std::size_t depth = scan.open.size();
  if (std::string(name) == "mesh" && depth >= 3 && scan.open[depth - 1] == "geometry" &&
      scan.open[depth - 2] == "visual" && scan.open[depth - 3] == "link")
    for (const XML_Char** a = attributes; a[0] != nullptr; a += 2)
      if (std::string(a[0]) == "filename")
        scan.meshes.push_back({a[1], static_cast<int>(XML_GetCurrentLineNumber(scan.parser))});
  scan.open.emplace_back(name);
}

void XMLCALL endElement(void* data, const XML_Char*) { static_cast<UrdfScan*>(data)->open.pop_back(); }

/// The meshes of the URDF's visuals, in the file's order; a text that is not
/// well-formed XML throws InputError naming its line.
std::vector<VisualMesh> visualMeshes(const std::string& path, const std::string& text) {
  UrdfScan scan;
  scan.parser = XML_ParserCreate(nullptr);
  if (scan.parser == nullptr) throw std::bad_alloc();
  XML_SetUserData(scan.parser, &scan);
  XML_SetElementHandler(scan.parser, startElement, endElement);
  const bool parsed = XML_Parse(scan.parser, text.data(), static_cast<int>(text.size()), XML_TRUE) == XML_STATUS_OK;
  const int line = static_cast<int>(XML_GetCurrentLineNumber(scan.parser));
  const std::string why = parsed ? "" : XML_ErrorString(XML_GetErrorCode(scan.parser));
  XML_ParserFree(scan.parser);
  if (!parsed) throw InputError(SourceLocation{path, line}, "", "not a URDF: the XML is malformed (" + why + ")");
  return std::move(scan.meshes);
}

/// A mesh file's path on this machine, else empty and why.
std::string meshLocation(const fs::path& urdf_folder, const std::string& name, std::string& problem) {
  if (isPackageUri(name)) return resolvePackageUri(name, KLEG_CMEEL_SHARE, problem);
  if (startsWith(name, kFileScheme)) return name.substr(std::string(kFileScheme).size());
  if (name.find("://") != std::string::npos) {
    problem = "not a local file";
    return "";
  }
  const fs::path path(name);
  return (path.is_absolute() ? path : urdf_folder / path).string();
}

/// Whether the page has a loader for the mesh: STL, COLLADA or OBJ, by the file's extension.
bool drawable(const std::string& name) {
  std::string extension = fs::path(name).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".stl" || extension == ".dae" || extension == ".obj";
}

}  // namespace

std::string urdfLocation(const std::string& solution_path, const std::string& urdf, std::string& problem) {
  if (isPackageUri(urdf) || startsWith(urdf, kFileScheme)) return meshLocation("", urdf, problem);
  const fs::path path(urdf);
  if (path.is_absolute()) return urdf;
  const fs::path beside = fs::path(solution_path).parent_path() / path;
  std::error_code error;
  return fs::exists(beside, error) ? beside.string() : urdf;
}

RobotFiles readRobotFiles(const std::string& solution_path, const std::string& written) {
  RobotFiles files;
  std::string problem;
  const std::string urdf_path = urdfLocation(solution_path, written, problem);
  files.urdf_path = urdf_path.empty() ? written : urdf_path;
  if (urdf_path.empty()) {
    files.problem = written + ": " + problem;
    return files;
  }
  const InputFile urdf = readInputFile(urdf_path, limits::kRobotFileBytes);
  if (urdf.problem.find("bytes kleg reads") != std::string::npos)
    throw InputError(SourceLocation{solution_path, 0}, "robot.urdf", urdf_path + " " + urdf.problem);
  if (!urdf.problem.empty()) {
    files.problem = urdf_path + " " + urdf.problem;
    return files;
  }
  const std::vector<VisualMesh> meshes = visualMeshes(urdf_path, urdf.text);
  files.urdf = {fs::path(urdf_path).filename().string(), gzip(urdf.text)};
  files.bytes = urdf.text.size();
  files.sha256 = sha256Hex(urdf.text);
  const fs::path folder = fs::path(urdf_path).parent_path();
  std::set<std::string> seen;
  std::size_t mesh_bytes = 0;
  for (const VisualMesh& mesh : meshes) {
    if (!seen.insert(mesh.name).second) continue;
    const SourceLocation where{urdf_path, mesh.line};
    if (seen.size() > static_cast<std::size_t>(limits::kMeshFiles))
      throw InputError(where, "mesh filename", "more than the " + std::to_string(limits::kMeshFiles) +
                                                   " mesh files kleg view reads of a robot");
    if (!drawable(mesh.name)) {
      files.missing.push_back({mesh.name, "not STL, COLLADA or OBJ"});
      continue;
    }
    std::string problem;
    const std::string path = meshLocation(folder, mesh.name, problem);
    if (path.empty()) {
      files.missing.push_back({mesh.name, problem});
      continue;
    }
    const InputFile file = readInputFile(path, limits::kMeshBytes);
    if (file.problem.find("bytes kleg reads") != std::string::npos)
      throw InputError(where, "mesh filename", path + " " + file.problem);
    if (!file.problem.empty()) {
      files.missing.push_back({mesh.name, path + " " + file.problem});
      continue;
    }
    mesh_bytes += file.text.size();
    if (mesh_bytes > limits::kMeshesBytes)
      throw InputError(where, "mesh filename", "the robot's mesh files come to more than the " +
                                                   std::to_string(limits::kMeshesBytes) + " bytes kleg view reads");
    files.meshes.push_back({mesh.name, gzip(file.text)});
  }
  files.bytes += mesh_bytes;
  return files;
}

std::string base64(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  const auto byte = [&](std::size_t i) { return static_cast<unsigned>(static_cast<unsigned char>(bytes[i])); };
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    text += {kDigits[v >> 18], kDigits[(v >> 12) & 63], kDigits[(v >> 6) & 63], kDigits[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = byte(i) << 16;
    text += {kDigits[v >> 18], kDigits[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = byte(i) << 16 | byte(i + 1) << 8;
    text += {kDigits[v >> 18], kDigits[(v >> 12) & 63], kDigits[(v >> 6) & 63], '='};
  }
  return text;
}

std::string gzip(const std::string& bytes) {
  z_stream stream{};
  // 15 + 16: a gzip header and trailer around the deflate stream.
  if (deflateInit2(&stream, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY) != Z_OK)
    throw std::runtime_error("zlib: cannot start compressing");
  std::string out(deflateBound(&stream, static_cast<uLong>(bytes.size())), '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  const int status = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (status != Z_STREAM_END) throw std::runtime_error("zlib: cannot compress");
  return out;
}

}  // namespace kleg::cli
