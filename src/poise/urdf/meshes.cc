#include "poise/urdf/meshes.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace poise::urdf {

namespace fs = std::filesystem;

namespace {

bool IsRegularFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

MeshLookup FindMesh(const std::string& uri, const std::string& urdf_dir,
                    const std::vector<std::string>& package_paths) {
  MeshLookup r;
  const auto tryPath = [&](const fs::path& p) {
    if (!r.found.empty()) return;
    const std::string s = p.lexically_normal().string();
    if (std::find(r.tried.begin(), r.tried.end(), s) != r.tried.end()) return;
    r.tried.push_back(s);
    if (IsRegularFile(p)) r.found = fs::absolute(p).lexically_normal().string();
  };
  const std::string package = "package://";
  const std::string file = "file://";
  if (uri.rfind(package, 0) == 0) {
    const std::string rest_of = uri.substr(package.size());
    const size_t slash = rest_of.find('/');
    const std::string pkg = rest_of.substr(0, slash);
    const std::string rest = slash == std::string::npos ? "" : rest_of.substr(slash + 1);
    for (const std::string& p : package_paths) {
      tryPath(fs::path(p) / pkg / rest);
      if (fs::absolute(p).lexically_normal().filename() == pkg) tryPath(fs::path(p) / rest);
    }
    // the ROS convention: the package folder is one of the URDF's own folders
    for (fs::path a = fs::absolute(urdf_dir).lexically_normal(); !a.empty(); a = a.parent_path()) {
      if (a.filename() == pkg) tryPath(a / rest);
      tryPath(a / pkg / rest);
      if (a == a.parent_path()) break;
    }
  } else if (uri.rfind(file, 0) == 0) {
    tryPath(fs::path(uri.substr(file.size())));
  } else if (fs::path(uri).is_absolute()) {
    tryPath(fs::path(uri));
  } else {
    tryPath(fs::path(urdf_dir) / uri);
  }
  return r;
}

bool MujocoReadsMesh(const std::string& path) {
  const std::string ext = Lower(fs::path(path).extension().string());
  if (ext == ".obj" || ext == ".msh") return true;
  if (ext != ".stl") return false;
  // binary STL only: an 80-byte header, a count of triangles, 50 bytes each
  std::ifstream in(path, std::ios::binary);
  char header[84] = {};
  if (!in.read(header, sizeof(header))) return false;
  uint32_t triangles = 0;
  std::memcpy(&triangles, header + 80, sizeof(triangles));
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  return !ec && size == 84 + 50 * static_cast<std::uintmax_t>(triangles);
}

std::string MeshConverter() {
  const char* env = std::getenv("POISE_ASSIMP");
  return env != nullptr && *env != '\0' ? env : "assimp";
}

void ConvertMeshToStl(const std::string& from, const std::string& to) {
  const std::string tool = MeshConverter();
  const std::string log = to + ".log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> args = {tool, "export", from, to, "-fstlb"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, tool.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  const std::string mesh = "mesh '" + from + "'";
  if (spawned != 0) {
    std::error_code ec;
    fs::remove(log, ec);
    throw std::runtime_error(mesh + ": MuJoCo 2.2.2 reads STL and OBJ meshes only, and the "
                             "converter '" + tool + "' could not be run (" +
                             std::strerror(spawned) + "): install Debian's assimp-utils "
                             "(apt-get install assimp-utils) or convert it to STL yourself");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::ostringstream out;
  out << std::ifstream(log).rdbuf();
  std::error_code ec;
  fs::remove(log, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !IsRegularFile(to)) {
    std::string said = out.str();
    if (said.size() > 400) said = said.substr(said.size() - 400);
    throw std::runtime_error(mesh + ": '" + tool + " export' failed to convert it to STL: " + said);
  }
}

}  // namespace poise::urdf
