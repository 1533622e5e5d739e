#pragma once
// Internal to marlo_render (not installed): a compiled and linked GLSL program with uniform
// setters by name. Needs a current context for its whole life.

#include <Eigen/Core>
#include <string>
#include <unordered_map>

namespace marlo::render {

class GlShaderProgram {
 public:
  // Throws std::runtime_error with `name`, the stage and the GLSL compiler's
  // log if either shader fails to compile or the program fails to link.
  GlShaderProgram(const std::string& name, const char* vertex_source, const char* fragment_source);
  ~GlShaderProgram();
  GlShaderProgram(const GlShaderProgram&) = delete;
  GlShaderProgram& operator=(const GlShaderProgram&) = delete;

  void Use() const;
  // Setting a uniform the program does not use (optimized away) does nothing.
  void Set(const char* uniform, const Eigen::Matrix4f& value);
  void Set(const char* uniform, const Eigen::Matrix3f& value);
  void Set(const char* uniform, const Eigen::Vector4f& value);
  void Set(const char* uniform, const Eigen::Vector3f& value);
  void Set(const char* uniform, const Eigen::Vector2f& value);
  void Set(const char* uniform, float value);
  void Set(const char* uniform, int value);

 private:
  int Location(const char* uniform);
  unsigned program_ = 0;
  std::unordered_map<std::string, int> locations_;
};

}  // namespace marlo::render
