// Rendering from Python, headless on OSMesa: env.render() as an RGB array with any set of
// overlays, and semdp.Recorder, which writes an H.264 MP4 and the per-frame JSON sidecar exactly
// as `semdp record` does (a temporary file renamed when complete; nothing left behind on error).
#include <sstream>

#include "app/python/py_common.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/loop/frame_record.h"
#include "ui/headless/osmesa_context.h"
#include "ui/io/image_io.h"
#include "ui/render/overlay_data.h"
#include "ui/render/scene_renderer.h"

namespace semdp::python {

// One GL context and scene renderer for one model and request (size, camera, quality).
class FrameRenderer {
 public:
  FrameRenderer(const Env& env, const RenderRequest& r)
      : model_(env.model()),
        request_(r),
        overlays_(ui::OverlaySet::Parse(r.overlays)),
        gl_(r.width, r.height),
        scene_(env.model(), ui::OffscreenRenderConfig(r.width, r.height, r.camera, r.quality)) {
    scene_.SetCamera(r.camera, env.robot_body());
  }

  bool Fits(const Env& env, const RenderRequest& r) const {
    return env.model() == model_ && r.width == request_.width && r.height == request_.height &&
           r.camera == request_.camera && r.quality == request_.quality;
  }
  void SetOverlays(const std::string& list) {
    if (list != request_.overlays)
      overlays_ = ui::OverlaySet::Parse(list), request_.overlays = list;
  }

  // RGB rows bottom-up, as GL gives them.
  // Without a runner, `totals` (episode reward, cost) go into the heads-up text.
  void Render(const Env& env, const SemdpRunner* runner, std::vector<uint8_t>* rgb,
              std::pair<double, double> totals = {0, 0}) {
    gl_.MakeCurrent();
    ui::OverlayData data;
    if (runner) {
      data = ui::OverlayDataFrom(*runner, "python");
    } else {
      data = ui::OverlayDataFromEnv(env, "python");
      data.episode_reward = totals.first;
      data.episode_cost = totals.second;
    }
    scene_.Render(env.data(), data, overlays_);
    scene_.ReadPixels(rgb);
  }

 private:
  const mjModel* model_;
  RenderRequest request_;
  ui::OverlaySet overlays_;
  ui::OsMesaContext gl_;
  ui::SceneRenderer scene_;
};

void FrameRendererDeleter::operator()(FrameRenderer* r) const {
  delete r;
}

namespace {

void CheckRequest(const RenderRequest& r) {
  if (r.width < 16 || r.width > 8192 || r.height < 16 || r.height > 8192)
    ThrowBadInput("the image size must be within 16..8192 on each side, got " +
                  std::to_string(r.width) + "x" + std::to_string(r.height));
  ui::OverlaySet::Parse(r.overlays);  // an unknown overlay name is bad input
}

// Makes (or remakes) the renderer in *slot for this env and request.
FrameRenderer& RendererFor(FrameRendererPtr* slot, const Env& env, const RenderRequest& r) {
  if (!*slot || !(*slot)->Fits(env, r)) {
    slot->reset();  // the old context goes first: one OSMesa buffer at a time
    slot->reset(new FrameRenderer(env, r));
  }
  (*slot)->SetOverlays(r.overlays);
  return **slot;
}

}  // namespace

py::array_t<uint8_t> RenderToArray(FrameRendererPtr* slot, const Env& env,
                                   const SemdpRunner* runner, const RenderRequest& request,
                                   std::pair<double, double> totals) {
  CheckRequest(request);
  std::vector<uint8_t> rgb;
  {
    py::gil_scoped_release release;
    RendererFor(slot, env, request).Render(env, runner, &rgb, totals);
  }
  const py::ssize_t w = request.width, h = request.height;
  py::array_t<uint8_t> out({h, w, py::ssize_t{3}});
  uint8_t* dst = out.mutable_data();
  for (py::ssize_t row = 0; row < h; ++row)  // flip to top-down, as images are stored
    std::copy(rgb.begin() + (h - 1 - row) * w * 3, rgb.begin() + (h - row) * w * 3,
              dst + row * w * 3);
  return out;
}

// An MP4 of the frames captured, with FILE.jsonl beside it (one JSON line per frame).
class PyRecorder {
 public:
  PyRecorder(const std::string& path, int width, int height, int fps, const std::string& camera,
             const std::string& overlays, bool quality)
      : path_(path), request_{width, height, camera, overlays, quality} {
    CheckRequest(request_);
    if (width % 2 || height % 2) ThrowBadInput("width and height must be even for H.264");
    if (fps < 1 || fps > 240) ThrowBadInput("fps must be within 1..240");
    sidecar_ = SidecarPath(path);
    if (ui::FindOnPath("ffmpeg").empty())
      ThrowRuntime("ffmpeg is not installed (apt-get install ffmpeg)");
    ui::CheckWritable(path_);
    ui::CheckWritable(sidecar_);
    video_ = std::make_unique<ui::VideoWriter>(path_, width, height, fps);
  }

  void CaptureEnv(const PyEnv& e) {
    CheckOpen();
    const Json line = EnvFrameRecord(frames_, e.env(), e.last_reward(), e.last_cost(),
                                     e.episode_reward(), e.episode_cost());
    py::gil_scoped_release release;
    Add(e.env(), nullptr, line, {e.episode_reward(), e.episode_cost()});
  }
  void CaptureSemdp(const PySemdpEnv& e) {
    CheckOpen();
    const Json line = LoopFrameRecord(frames_, e.runner());
    py::gil_scoped_release release;
    Add(e.env(), &e.runner(), line);
  }
  // From SemdpEnv.step, with the GIL already released.
  void CaptureLoop(const SemdpRunner& r) {
    CheckOpen();
    Add(r.env(), &r, LoopFrameRecord(frames_, r));
  }

  py::dict Close() {
    CheckOpen();
    {
      py::gil_scoped_release release;
      video_->Finish();
      WriteFileAtomic(sidecar_, lines_.str());
    }
    video_.reset();
    closed_ = true;
    py::dict d;
    d["path"] = path_;
    d["sidecar"] = sidecar_;
    d["frames"] = frames_;
    return d;
  }
  // Leaves nothing behind (the context manager's exit on an exception).
  void Abandon() {
    video_.reset();
    closed_ = true;
  }
  int frames() const { return frames_; }
  bool closed() const { return closed_; }

 private:
  void CheckOpen() const {
    if (closed_) ThrowBadInput("this recorder is closed");
  }
  void Add(const Env& env, const SemdpRunner* runner, const Json& line,
           std::pair<double, double> totals = {0, 0}) {
    RendererFor(&renderer_, env, request_).Render(env, runner, &rgb_, totals);
    video_->AddFrame(rgb_);
    lines_ << line.Dump() << "\n";
    ++frames_;
  }

  std::string path_, sidecar_;
  RenderRequest request_;
  std::unique_ptr<ui::VideoWriter> video_;
  FrameRendererPtr renderer_;
  std::ostringstream lines_;
  std::vector<uint8_t> rgb_;
  int frames_ = 0;
  bool closed_ = false;
};

void CaptureLoopFrame(PyRecorder* recorder, const SemdpRunner& runner) {
  recorder->CaptureLoop(runner);
}

PyRecorder* RecorderFrom(const py::object& recorder) {
  if (!py::isinstance<PyRecorder>(recorder)) ThrowBadInput("record_to takes a semdp.Recorder");
  return recorder.cast<PyRecorder*>();
}

void BindRender(py::module_& m) {
  m.def(
      "save_png",
      [](const std::string& path, const py::array_t<uint8_t, py::array::c_style>& image) {
        if (image.ndim() != 3 || image.shape(2) != 3)
          ThrowBadInput("save_png takes a uint8 image of shape (height, width, 3)");
        const int h = static_cast<int>(image.shape(0)), w = static_cast<int>(image.shape(1));
        std::vector<uint8_t> rgb(static_cast<size_t>(w) * h * 3);
        for (int row = 0; row < h; ++row)  // bottom-up, as the writer takes GL's rows
          std::copy(image.data(row, 0, 0), image.data(row, 0, 0) + w * 3,
                    rgb.begin() + static_cast<size_t>(h - 1 - row) * w * 3);
        ui::CheckWritable(path);
        ui::WritePngAtomic(path, rgb, w, h);
      },
      py::arg("path"), py::arg("image"), "writes an (height, width, 3) uint8 image as PNG");

  py::class_<PyRecorder>(m, "Recorder",
                         "An H.264 MP4 of captured frames and FILE.jsonl beside it, as `semdp "
                         "record` writes them; nothing is left behind unless close() succeeds")
      .def(py::init<const std::string&, int, int, int, const std::string&, const std::string&,
                    bool>(),
           py::arg("path"), py::arg("width") = 640, py::arg("height") = 360, py::arg("fps") = 30,
           py::arg("camera") = "follow", py::arg("overlays") = "all", py::arg("quality") = false)
      .def("capture", &PyRecorder::CaptureEnv, py::arg("env"), "add one frame of an Env")
      .def("capture", &PyRecorder::CaptureSemdp, py::arg("env"), "add one frame of a SemdpEnv")
      .def("close", &PyRecorder::Close,
           "finish the video and write the sidecar -> {path, sidecar, frames}")
      .def_property_readonly("frames", &PyRecorder::frames)
      .def("__enter__", [](py::object self) { return self; })
      .def("__exit__",
           [](PyRecorder& r, const py::object& type, const py::object&, const py::object&) {
             if (r.closed()) return;
             if (type.is_none())
               r.Close();
             else
               r.Abandon();
           });
}

}  // namespace semdp::python
