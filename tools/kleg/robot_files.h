#pragma once
/// The files of a planned robot that the viewer page carries: its URDF and
/// the mesh files its links' <visual> elements name, each gzip-compressed,
/// so that the page draws the robot without reaching any file.

#include <cstddef>
#include <string>
#include <vector>

namespace kleg::cli {

/// A file as the page holds it: its name as the URDF writes it
/// ("package://go2_description/visuals/base.dae", "meshes/foot.stl") and its
/// bytes, gzip-compressed.
struct EmbeddedFile {
  std::string name;
  std::string gzip;
};

/// A mesh file the page cannot draw, and why ("does not exist", "no package
/// example-robot-data on ROS_PACKAGE_PATH, ...", "not STL, COLLADA or OBJ").
struct MissingMesh {
  std::string name;
  std::string problem;
};

struct RobotFiles {
  std::string urdf_path;  ///< the URDF as read
  /// Why the URDF was not read ("… does not exist"): then the page draws the
  /// centroidal plan alone. Empty when it was.
  std::string problem;
  EmbeddedFile urdf;      ///< named by its file name
  std::vector<EmbeddedFile> meshes;  ///< each file once, in the URDF's order
  std::vector<MissingMesh> missing;  ///< each file once, in the URDF's order
  std::size_t bytes = 0;  ///< of the URDF and the meshes read, before compression
  std::string sha256;     ///< of the URDF's bytes, when it was read
};

/// Reads the URDF that robot.urdf names (`written`: package:// or file:// as
/// a mesh's path, a relative path against `solution_path`'s folder if it is
/// there, else the working folder's) and every mesh file its <visual>
/// elements name (package://NAME/… through core's resolvePackageUri, file://… as
/// a path, a relative path against the URDF's folder). The URDF over
/// limits::kRobotFileBytes, a mesh over limits::kMeshBytes, meshes over
/// limits::kMeshesBytes together or more than limits::kMeshFiles of them
/// throw InputError naming the file, line and key (`solution_path`'s
/// robot.urdf for the URDF, the URDF's line and `mesh filename` for a
/// mesh), as does a URDF that is not XML; a mesh that cannot be found or
/// read is listed in `missing`, and a URDF that cannot be found or read
/// gives `problem`.
/// Where robot.urdf lies: a package:// or file:// path as a mesh's, a
/// relative one against the solution's folder if it is there, else as
/// written (the working folder's). Empty, with `problem`, for a package://
/// path that no package folder holds.
std::string urdfLocation(const std::string& solution_path, const std::string& urdf, std::string& problem);

RobotFiles readRobotFiles(const std::string& solution_path, const std::string& written);

/// Bytes as base64 (RFC 4648, padded), for a page's JSON.
std::string base64(const std::string& bytes);

/// Bytes as a gzip member (RFC 1952), as the page's DecompressionStream reads it.
std::string gzip(const std::string& bytes);

}  // namespace kleg::cli
