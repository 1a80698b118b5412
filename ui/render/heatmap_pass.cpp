#include "ui/render/heatmap_pass.h"

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "ui/render/gl_headers.h"

namespace semdp::ui {
namespace {

GLuint Compile(GLenum kind, const std::string& source, const std::string& path) {
  const GLuint s = glCreateShader(kind);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof(log) - 1, nullptr, log);
    glDeleteShader(s);
    ThrowRuntime("shader " + path + " does not compile: " + log);
  }
  return s;
}

}  // namespace

HeatmapPass::HeatmapPass(const std::string& dir) {
  const std::string vpath = dir + "/clearance_heatmap.vert",
                    fpath = dir + "/clearance_heatmap.frag";
  const GLuint vs = Compile(GL_VERTEX_SHADER, ReadFile(vpath), vpath);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, ReadFile(fpath), fpath);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(program_, sizeof(log) - 1, nullptr, log);
    ThrowRuntime(std::string("heat map shaders do not link: ") + log);
  }
  loc_points_ = glGetUniformLocation(program_, "points");
  loc_count_ = glGetUniformLocation(program_, "point_count");
  loc_eps_ = glGetUniformLocation(program_, "eps");
  loc_opacity_ = glGetUniformLocation(program_, "opacity");
}

HeatmapPass::~HeatmapPass() {
  if (program_ != 0) glDeleteProgram(program_);
}

void HeatmapPass::Draw(const CameraMatrices& cam, const std::vector<Vec2>& points, double eps_m,
                       double half_extent_m, float opacity) {
  if (points.size() > static_cast<size_t>(kHeatmapMaxPoints))
    ThrowRuntime("the heat map takes at most " + std::to_string(kHeatmapMaxPoints) +
                 " obstacle points, got " + std::to_string(points.size()));
  std::vector<float> flat;
  for (const Vec2& p : points) {
    flat.push_back(static_cast<float>(p.x()));
    flat.push_back(static_cast<float>(p.y()));
  }
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glMatrixMode(GL_PROJECTION);
  glPushMatrix();
  glLoadMatrixf(cam.projection.data());
  glMatrixMode(GL_MODELVIEW);
  glPushMatrix();
  glLoadMatrixf(cam.view.data());
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(program_);
  if (!flat.empty()) glUniform2fv(loc_points_, static_cast<GLsizei>(points.size()), flat.data());
  glUniform1i(loc_count_, static_cast<GLint>(points.size()));
  glUniform1f(loc_eps_, static_cast<float>(eps_m));
  glUniform1f(loc_opacity_, opacity);
  const float e = static_cast<float>(half_extent_m), z = static_cast<float>(kHeatmapZ);
  glBegin(GL_QUADS);
  glVertex3f(-e, -e, z);
  glVertex3f(e, -e, z);
  glVertex3f(e, e, z);
  glVertex3f(-e, e, z);
  glEnd();
  glUseProgram(0);
  glMatrixMode(GL_PROJECTION);
  glPopMatrix();
  glMatrixMode(GL_MODELVIEW);
  glPopMatrix();
  glPopAttrib();
}

}  // namespace semdp::ui
