#include "render/offscreen_renderer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "render/bitmap_font.h"
#include "render/internal/gl_api.h"
#include "render/internal/gl_mesh.h"
#include "render/internal/gl_shader_program.h"
#include "render/internal/osmesa_context.h"
#include "render/stl_reader.h"

namespace marlo::render {
namespace {

// One program draws everything lit: robot shapes and the terrain (which adds
// grid lines). Positions are world metres throughout.
constexpr char kLitVertexShader[] = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat3 normal_matrix;
uniform mat4 view_projection;
uniform mat4 light_view_projection;
out vec3 world_position;
out vec3 world_normal;
out vec4 light_space_position;
void main() {
  vec4 world = model * vec4(position, 1.0);
  world_position = world.xyz;
  world_normal = normal_matrix * normal;
  light_space_position = light_view_projection * world;
  gl_Position = view_projection * world;
}
)";

constexpr char kLitFragmentShader[] = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
in vec4 light_space_position;
out vec4 fragment_colour;
uniform vec4 base_colour;
uniform vec3 to_light;          // unit, world
uniform vec3 eye_position;
uniform float specular_strength;
uniform int draw_grid;
uniform float grid_spacing;
uniform int use_shadows;
uniform sampler2DShadow shadow_map;
uniform float shadow_bias;
uniform vec3 sky_colour;
uniform vec2 fog_centre;        // horizontal distance from here sets the fog
uniform vec2 fog_range;         // start, end (m)

float LitFraction() {
  if (use_shadows == 0) return 1.0;
  vec3 p = light_space_position.xyz / light_space_position.w * 0.5 + 0.5;
  if (p.x <= 0.0 || p.x >= 1.0 || p.y <= 0.0 || p.y >= 1.0 || p.z >= 1.0) return 1.0;
  // One hardware-filtered tap: the 2x2 bilinear comparison softens the edge
  // enough, and on a software rasterizer every extra tap costs frame time.
  return texture(shadow_map, vec3(p.xy, p.z - shadow_bias));
}

// 1 on a grid line, 0 between, anti-aliased with the screen-space derivative.
float GridLine(float spacing) {
  vec2 cell = world_position.xy / spacing;
  vec2 width = max(fwidth(cell), vec2(1e-4));
  vec2 distance_to_line = abs(fract(cell - 0.5) - 0.5) / width;
  return 1.0 - min(min(distance_to_line.x, distance_to_line.y), 1.0);
}

void main() {
  vec3 n = normalize(world_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 colour = base_colour.rgb;
  if (draw_grid == 1) {
    float line = max(0.25 * GridLine(grid_spacing), 0.45 * GridLine(2.0 * grid_spacing));
    colour *= 1.0 - line;
  }
  float diffuse = max(dot(n, to_light), 0.0);
  vec3 to_eye = normalize(eye_position - world_position);
  vec3 halfway = normalize(to_light + to_eye);
  float specular = diffuse > 0.0 ? specular_strength * pow(max(dot(n, halfway), 0.0), 32.0) : 0.0;
  float lit = LitFraction();
  vec3 shaded = colour * (0.38 + 0.62 * diffuse * lit) + vec3(specular * lit);
  float fog = smoothstep(fog_range.x, fog_range.y, length(world_position.xy - fog_centre));
  fragment_colour = vec4(mix(shaded, sky_colour, fog), 1.0);
}
)";

constexpr char kDepthVertexShader[] = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 model;
uniform mat4 light_view_projection;
void main() { gl_Position = light_view_projection * model * vec4(position, 1.0); }
)";

constexpr char kDepthFragmentShader[] = R"(#version 330 core
void main() {}
)";

struct DrawableShape {
  std::unique_ptr<GlMesh> mesh;
  Eigen::Isometry3d origin;
  Eigen::Vector4f colour;
};

struct DrawableLink {
  std::string name;
  std::vector<DrawableShape> shapes;
};

std::string Lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

TriangleMesh MeshForVisual(const plants::Link& link, std::size_t index,
                           const plants::VisualShape& visual) {
  const std::string where = "link '" + link.name + "' visual " + std::to_string(index) + ": ";
  try {
    switch (visual.kind) {
      case plants::VisualShape::Kind::kBox:
        return MakeBoxMesh(visual.size);
      case plants::VisualShape::Kind::kCylinder:
        return MakeCylinderMesh(visual.size.x(), visual.size.y());
      case plants::VisualShape::Kind::kSphere:
        return MakeSphereMesh(visual.size.x());
      case plants::VisualShape::Kind::kMesh: {
        const std::filesystem::path path(visual.mesh_file);
        if (Lowercase(path.extension().string()) != ".stl") {
          throw std::runtime_error("mesh file " + visual.mesh_file +
                                   " is not STL; only .stl meshes are supported");
        }
        const Eigen::Vector3d scale = visual.size.isZero() ? Eigen::Vector3d::Ones() : visual.size;
        return LoadStlMesh(path, scale);
      }
    }
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(where + error.what());
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(where + error.what());
  }
  throw std::invalid_argument(where + "unknown shape kind");
}

Eigen::Matrix4d LookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  camera.up = up;
  return camera.View();
}

Eigen::Matrix4d Orthographic(double half_width, double near_plane, double far_plane) {
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();
  projection(0, 0) = 1 / half_width;
  projection(1, 1) = 1 / half_width;
  projection(2, 2) = -2 / (far_plane - near_plane);
  projection(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
  return projection;
}

void RequireFinite(const Eigen::Isometry3d& pose, const std::string& what) {
  if (!pose.matrix().allFinite()) {
    throw std::invalid_argument("OffscreenRenderer::Render: the pose of " + what +
                                " is not finite (NaN or infinity)");
  }
}

std::string FormatNumber(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

struct OffscreenRenderer::Impl {
  Impl(const plants::RobotDescription& robot, TerrainSurface surface, RenderOptions render_options)
      : options((render_options.Validate(), std::move(render_options))),
        terrain(std::move(surface)),
        context(options.width, options.height) {
    lit = std::make_unique<GlShaderProgram>("lit", kLitVertexShader, kLitFragmentShader);
    depth =
        std::make_unique<GlShaderProgram>("shadow depth", kDepthVertexShader, kDepthFragmentShader);
    robot_name = robot.name;
    for (const plants::Link& link : robot.links) {
      link_names.insert(link.name);
      DrawableLink drawable{link.name, {}};
      for (std::size_t i = 0; i < link.visuals.size(); ++i) {
        const plants::VisualShape& visual = link.visuals[i];
        if (visual.kind == plants::VisualShape::Kind::kMesh && visual.mesh_missing) {
          warnings.push_back("link '" + link.name + "' visual " + std::to_string(i) + ": mesh \"" +
                             visual.mesh_file + "\" was not found; drawn as a placeholder cube");
          drawable.shapes.push_back(
              {std::make_unique<GlMesh>(MakeBoxMesh(Eigen::Vector3d::Constant(kPlaceholderSize))),
               visual.origin, visual.rgba.cast<float>()});
          continue;
        }
        drawable.shapes.push_back({std::make_unique<GlMesh>(MeshForVisual(link, i, visual)),
                                   visual.origin, visual.rgba.cast<float>()});
      }
      if (!drawable.shapes.empty()) links.push_back(std::move(drawable));
    }
    CreateShadowMap();
    if (options.msaa_samples > 1) CreateMultisampleTarget();
    glEnable(GL_DEPTH_TEST);
    gl::CheckError("creating the renderer");
  }

  ~Impl() {
    // GL objects die while their context is current, before the context.
    context.MakeCurrent();
    links.clear();
    terrain_mesh.reset();
    lit.reset();
    depth.reset();
    glDeleteFramebuffers(1, &shadow_framebuffer);
    glDeleteTextures(1, &shadow_texture);
    if (msaa_framebuffer != 0) {
      glDeleteFramebuffers(1, &msaa_framebuffer);
      glDeleteRenderbuffers(1, &msaa_colour);
      glDeleteRenderbuffers(1, &msaa_depth);
    }
  }

  void CreateShadowMap() {
    glGenTextures(1, &shadow_texture);
    glBindTexture(GL_TEXTURE_2D, shadow_texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, options.shadow_map_size,
                 options.shadow_map_size, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &shadow_framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("OffscreenRenderer: the shadow map framebuffer is incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::CheckError("creating the shadow map");
  }

  void CreateMultisampleTarget() {
    glGenFramebuffers(1, &msaa_framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, msaa_framebuffer);
    glGenRenderbuffers(1, &msaa_colour);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_colour);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.msaa_samples, GL_RGBA8, options.width,
                                     options.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour);
    glGenRenderbuffers(1, &msaa_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, options.msaa_samples, GL_DEPTH_COMPONENT24,
                                     options.width, options.height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("OffscreenRenderer: the " + std::to_string(options.msaa_samples) +
                               "x multisample framebuffer is incomplete");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::CheckError("creating the multisample framebuffer");
  }

  // Re-meshes the terrain window when the target has left the middle of its
  // detailed part.
  void UpdateTerrain(const Eigen::Vector3d& target) {
    if (!terrain.height) return;
    const double detail = options.terrain_detail_radius;
    if (terrain_mesh && (target.head<2>() - terrain_centre).cwiseAbs().maxCoeff() < 0.25 * detail) {
      return;
    }
    // Snap the centre to the fine grid so the near mesh does not shimmer as it moves.
    const double dx = options.terrain_spacing;
    const double dy = options.terrain_spacing_y > 0 ? options.terrain_spacing_y : dx;
    terrain_centre =
        Eigen::Vector2d(std::round(target.x() / dx) * dx, std::round(target.y() / dy) * dy);
    const double half = options.terrain_half_extent;
    constexpr double kCoarsest = 0.5;
    const std::vector<double> xs =
        GradedSamples(terrain_centre.x(), half, dx, detail, std::max(kCoarsest, dx));
    const std::vector<double> ys =
        GradedSamples(terrain_centre.y(), half, dy, detail, std::max(kCoarsest, dy));
    terrain_mesh.reset();
    terrain_mesh = std::make_unique<GlMesh>(MakeTerrainMesh(terrain, xs, ys));
    ++terrain_rebuilds;
  }

  void DrawRobot(GlShaderProgram& program, const SceneFrame& frame, bool lit_pass) {
    for (const DrawableLink& link : links) {
      const auto pose = frame.link_poses.find(link.name);
      if (pose == frame.link_poses.end()) continue;
      for (const DrawableShape& shape : link.shapes) {
        const Eigen::Isometry3d model = pose->second * shape.origin;
        program.Set("model", Eigen::Matrix4f(model.matrix().cast<float>()));
        if (lit_pass) {
          program.Set("normal_matrix", Eigen::Matrix3f(model.linear().cast<float>()));
          program.Set("base_colour", shape.colour);
        }
        shape.mesh->Draw();
      }
    }
  }

  Image Render(const SceneFrame& frame) {
    context.MakeCurrent();
    RequireFinite(frame.torso_pose, "the torso");
    for (const auto& [name, pose] : frame.link_poses) {
      if (link_names.count(name) == 0) {
        // A misspelt link would otherwise silently vanish from the video.
        throw std::invalid_argument("OffscreenRenderer::Render: the frame poses link '" + name +
                                    "', which robot '" + robot_name + "' does not have");
      }
      RequireFinite(pose, "link '" + name + "'");
    }
    const Camera camera = CameraFor(frame);
    UpdateTerrain(camera.target);

    const Eigen::Vector3d light_direction = options.light_direction.normalized();
    const Eigen::Vector3d light_up =
        std::abs(light_direction.z()) > 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
    constexpr double kLightDistance = 10;
    const Eigen::Matrix4f light_view_projection =
        (Orthographic(options.shadow_extent, 0.1, 2 * kLightDistance) *
         LookAt(camera.target - kLightDistance * light_direction, camera.target, light_up))
            .cast<float>();

    if (options.shadows) {
      glBindFramebuffer(GL_FRAMEBUFFER, shadow_framebuffer);
      glViewport(0, 0, options.shadow_map_size, options.shadow_map_size);
      glClear(GL_DEPTH_BUFFER_BIT);
      // Slope-scaled offset keeps lit surfaces from shadowing themselves.
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(2.0f, 4.0f);
      depth->Use();
      depth->Set("light_view_projection", light_view_projection);
      DrawRobot(*depth, frame, false);
      if (options.terrain_casts_shadows && terrain_mesh) {
        depth->Set("model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
        terrain_mesh->Draw();
      }
      glDisable(GL_POLYGON_OFFSET_FILL);
    }

    glBindFramebuffer(GL_FRAMEBUFFER, msaa_framebuffer);  // 0 = OSMesa's buffer
    glViewport(0, 0, options.width, options.height);
    const Eigen::Vector3f sky = options.sky_colour.cast<float>();
    glClearColor(sky.x(), sky.y(), sky.z(), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    lit->Use();
    lit->Set("view_projection",
             Eigen::Matrix4f((camera.Projection() * camera.View()).cast<float>()));
    lit->Set("light_view_projection", light_view_projection);
    lit->Set("to_light", Eigen::Vector3f((-light_direction).cast<float>()));
    lit->Set("eye_position", Eigen::Vector3f(camera.eye.cast<float>()));
    lit->Set("use_shadows", options.shadows ? 1 : 0);
    lit->Set("shadow_bias", 0.0006f);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, shadow_texture);
    lit->Set("shadow_map", 0);
    lit->Set("sky_colour", sky);
    lit->Set("fog_centre", Eigen::Vector2f(camera.target.head<2>().cast<float>()));
    lit->Set("fog_range", Eigen::Vector2f(static_cast<float>(0.45 * options.terrain_half_extent),
                                          static_cast<float>(0.72 * options.terrain_half_extent)));
    lit->Set("grid_spacing", static_cast<float>(options.grid_spacing));
    if (terrain_mesh) {
      lit->Set("model", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
      lit->Set("normal_matrix", Eigen::Matrix3f(Eigen::Matrix3f::Identity()));
      Eigen::Vector4f terrain_colour;
      terrain_colour << options.terrain_colour.cast<float>(), 1.0f;
      lit->Set("base_colour", terrain_colour);
      lit->Set("specular_strength", 0.04f);
      lit->Set("draw_grid", 1);
      terrain_mesh->Draw();
    }
    lit->Set("specular_strength", 0.25f);
    lit->Set("draw_grid", 0);
    DrawRobot(*lit, frame, true);

    if (msaa_framebuffer != 0) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_framebuffer);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height,
                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    glFinish();
    gl::CheckError("rendering a frame");

    Image image = ReadBack();
    if (options.overlay) DrawOverlay(image, frame);
    return image;
  }

  // OSMesa's buffer is RGBA with the bottom row first; images are RGB, top first.
  Image ReadBack() const {
    Image image(options.width, options.height);
    const std::uint8_t* rgba = context.rgba();
    for (int y = 0; y < options.height; ++y) {
      const std::uint8_t* source =
          rgba + static_cast<std::size_t>(options.height - 1 - y) * options.width * 4;
      std::uint8_t* target = image.rgb.data() + static_cast<std::size_t>(y) * options.width * 3;
      for (int x = 0; x < options.width; ++x) {
        target[3 * x] = source[4 * x];
        target[3 * x + 1] = source[4 * x + 1];
        target[3 * x + 2] = source[4 * x + 2];
      }
    }
    return image;
  }

  void DrawOverlay(Image& image, const SceneFrame& frame) const {
    const int scale = std::max(1, options.height / 240);
    const int line_height = (kGlyphHeight + 3) * scale;
    std::vector<std::string> lines = {FormatNumber("t %.2f s", frame.time)};
    if (frame.commanded_speed) {
      lines.push_back(FormatNumber("v cmd %+.2f m/s", *frame.commanded_speed));
    }
    if (frame.measured_speed) {
      lines.push_back(FormatNumber("v meas %+.2f m/s", *frame.measured_speed));
    }
    int y = 3 * scale;
    for (const std::string& line : lines) {
      DrawText(image, 4 * scale, y, line, {255, 255, 255}, scale);
      y += line_height;
    }
  }

  Camera CameraFor(const SceneFrame& frame) const {
    return FollowCamera(options.camera, frame.torso_pose.translation(), frame.time, options.width,
                        options.height);
  }

  RenderOptions options;
  TerrainSurface terrain;
  OsMesaContext context;  // declared before every GL object: destroyed after them
  std::unique_ptr<GlShaderProgram> lit;
  std::unique_ptr<GlShaderProgram> depth;
  std::vector<DrawableLink> links;
  std::set<std::string> link_names;
  std::string robot_name;
  std::vector<std::string> warnings;
  std::unique_ptr<GlMesh> terrain_mesh;
  Eigen::Vector2d terrain_centre = Eigen::Vector2d::Zero();
  int terrain_rebuilds = 0;
  unsigned shadow_framebuffer = 0, shadow_texture = 0;
  unsigned msaa_framebuffer = 0, msaa_colour = 0, msaa_depth = 0;
};

OffscreenRenderer::OffscreenRenderer(const plants::RobotDescription& robot, TerrainSurface terrain,
                                     RenderOptions options)
    : impl_(std::make_unique<Impl>(robot, std::move(terrain), std::move(options))) {}

OffscreenRenderer::OffscreenRenderer(const plants::RobotDescription& robot, HeightFunction terrain,
                                     RenderOptions options)
    : OffscreenRenderer(robot, TerrainSurface{std::move(terrain), {}}, std::move(options)) {}

OffscreenRenderer::~OffscreenRenderer() = default;

Image OffscreenRenderer::Render(const SceneFrame& frame) { return impl_->Render(frame); }

Camera OffscreenRenderer::CameraFor(const SceneFrame& frame) const {
  return impl_->CameraFor(frame);
}

const RenderOptions& OffscreenRenderer::options() const { return impl_->options; }

std::size_t OffscreenRenderer::terrain_triangle_count() const {
  return impl_->terrain_mesh ? impl_->terrain_mesh->triangle_count() : 0;
}

int OffscreenRenderer::terrain_rebuild_count() const { return impl_->terrain_rebuilds; }

const std::vector<std::string>& OffscreenRenderer::warnings() const { return impl_->warnings; }

std::string OffscreenRenderer::gl_description() const {
  impl_->context.MakeCurrent();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", " + (version ? version : "?");
}

}  // namespace marlo::render
