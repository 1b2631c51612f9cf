#pragma once
// Where a URDF's mesh files are, and the ones MuJoCo 2.2.2 cannot read made readable.
// URDFs name meshes as ROS does: `package://PKG/path` (relative to the package PKG's
// folder), `file:///abs/path`, or a path relative to the URDF's folder.

#include <string>
#include <vector>

namespace poise::urdf {

// Where a mesh reference was looked for, and where it was found (empty: nowhere).
struct MeshLookup {
  std::string found;
  std::vector<std::string> tried;
};

// `package://PKG/rest`: each package path P as P/PKG/rest, and as P/rest when P's own
// folder is named PKG; then the ROS convention, the URDF's folder and each folder above
// it: A/rest when A is named PKG, and A/PKG/rest. `file://` and absolute paths as they
// are; other paths relative to the URDF's folder. The first regular file found wins.
MeshLookup FindMesh(const std::string& uri, const std::string& urdf_dir,
                    const std::vector<std::string>& package_paths);

// Whether MuJoCo 2.2.2 reads the file as a mesh: OBJ, MSH and binary STL (by extension, any
// case; an STL by its size: an ASCII one is not read).
bool MujocoReadsMesh(const std::string& path);

// The converter for other formats (COLLADA .dae and the rest Open Asset Import reads):
// Debian's `assimp` command (assimp-utils), or the program named by $POISE_ASSIMP.
std::string MeshConverter();

// Converts `from` into a binary STL at `to` with the converter. Throws std::runtime_error
// naming the mesh when the converter is missing (with the package that has it) or fails.
void ConvertMeshToStl(const std::string& from, const std::string& to);

}  // namespace poise::urdf
