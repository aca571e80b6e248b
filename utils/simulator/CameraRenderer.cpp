#include "CameraRenderer.hpp"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "utils/XorShift32.hpp"

namespace sim {

struct CameraRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // OSMesa's default framebuffer (MuJoCo draws to its own FBO)
  mjrContext con;
  mjvScene scene;
  mjvOption option;
  mjvCamera camera;
  int width = 0, height = 0;
  bool madeContext = false, madeScene = false;

  void makeCurrent() {
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("OSMesa: cannot make the rendering context current");
  }
};

CameraRenderer::CameraRenderer(const mjModel* m, const CameraConfig& config)
    : config_(config), gl_(std::make_unique<Gl>()), rng_(config.seed) {
  Gl& g = *gl_;
  g.width = config.width;
  g.height = config.height;
  if (m->vis.global.offwidth < g.width || m->vis.global.offheight < g.height)
    throw std::runtime_error("camera renderer: the model's offscreen buffer is smaller than the camera image");
  g.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!g.context) throw std::runtime_error("OSMesa: cannot create a rendering context");
  g.buffer.resize(static_cast<std::size_t>(g.width) * g.height * 4);
  g.makeCurrent();
  mjr_defaultContext(&g.con);
  mjr_makeContext(m, &g.con, mjFONTSCALE_100);
  g.madeContext = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &g.con);
  if (g.con.currentBuffer != mjFB_OFFSCREEN)
    throw std::runtime_error("MuJoCo renderer: no offscreen framebuffer in this GL context");
  mjv_defaultScene(&g.scene);
  mjv_makeScene(m, &g.scene, 4000);
  g.madeScene = true;
  mjv_defaultOption(&g.option);
  for (int i = 0; i < mjNGROUP; ++i) {
    g.option.geomgroup[i] = 1;  // field markings and robots alike
    g.option.sitegroup[i] = 0;  // sensor frames are invisible
  }
  mjv_defaultCamera(&g.camera);
  g.camera.type = mjCAMERA_FIXED;
}

CameraRenderer::~CameraRenderer() {
  if (!gl_) return;
  if (gl_->context) {
    OSMesaMakeCurrent(gl_->context, gl_->buffer.data(), GL_UNSIGNED_BYTE, gl_->width, gl_->height);
    if (gl_->madeScene) mjv_freeScene(&gl_->scene);
    if (gl_->madeContext) mjr_freeContext(&gl_->con);
    OSMesaDestroyContext(gl_->context);
  }
}

void CameraRenderer::renderRgb(const mjModel* m, mjData* d, int camId, std::vector<std::uint8_t>& rgb) {
  Gl& g = *gl_;
  if (camId < 0 || camId >= m->ncam) throw std::runtime_error("camera renderer: no camera " + std::to_string(camId));
  g.makeCurrent();
  g.camera.fixedcamid = camId;
  mjv_updateScene(m, d, &g.option, nullptr, &g.camera, mjCAT_ALL, &g.scene);
  const mjrRect viewport{0, 0, g.width, g.height};
  mjr_setBuffer(mjFB_OFFSCREEN, &g.con);
  mjr_render(viewport, &g.scene, &g.con);
  const std::size_t row = static_cast<std::size_t>(g.width) * 3;
  flipped_.resize(row * g.height);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &g.con);
  // GL rows run bottom-up; images run top-down.
  rgb.resize(row * g.height);
  for (int y = 0; y < g.height; ++y)
    std::memcpy(&rgb[row * y], &flipped_[row * (g.height - 1 - y)], row);
}

namespace {

// A running-sum box blur of `length` pixels along x (horizontal) or y.
void boxBlur(std::vector<std::uint8_t>& img, std::vector<std::uint8_t>& tmp, int w, int h, int length,
             bool horizontal) {
  if (length < 2) return;
  tmp = img;
  const int half = length / 2;
  const int lines = horizontal ? h : w, n = horizontal ? w : h;
  auto at = [&](int line, int i) -> std::size_t {
    return horizontal ? (static_cast<std::size_t>(line) * w + i) * 3 : (static_cast<std::size_t>(i) * w + line) * 3;
  };
  for (int line = 0; line < lines; ++line)
    for (int c = 0; c < 3; ++c) {
      int sum = 0, count = 0;
      for (int i = -half; i < n + half; ++i) {
        const int add = i + half, drop = i - half - 1;
        if (add < n) sum += tmp[at(line, add) + c], ++count;
        if (drop >= 0) sum -= tmp[at(line, drop) + c], --count;
        if (i >= 0 && i < n) img[at(line, i) + c] = static_cast<std::uint8_t>(sum / std::max(count, 1));
      }
    }
}

}  // namespace

void rollingShutter(std::vector<std::uint8_t>& rgb, std::vector<std::uint8_t>& tmp, int w, int h, double f,
                    double rateRight, double rateUp, double readout) {
  if (readout <= 0 || h < 2) return;
  const double perRow = readout / (h - 1), mid = (h - 1) / 2.0;
  const double kx = f * rateUp * perRow, ky = f * rateRight * perRow;  // pixels of shift per row from the middle
  if (std::fabs(kx) * mid < 0.5 && std::fabs(ky) * mid < 0.5) return;
  tmp = rgb;
  const std::size_t row = static_cast<std::size_t>(w) * 3;
  for (int y = 0; y < h; ++y) {
    const int dx = static_cast<int>(std::lround(kx * (y - mid)));
    const int sy = std::clamp(y - static_cast<int>(std::lround(ky * (y - mid))), 0, h - 1);
    const std::uint8_t* src = &tmp[row * sy];
    std::uint8_t* dst = &rgb[row * y];
    for (int x = 0; x < w; ++x) {
      const std::size_t sx = static_cast<std::size_t>(std::clamp(x - dx, 0, w - 1)) * 3;
      dst[3 * x] = src[sx], dst[3 * x + 1] = src[sx + 1], dst[3 * x + 2] = src[sx + 2];
    }
  }
}

void CameraRenderer::applyEffects(const mjModel* m, mjData* d, int camId, std::vector<std::uint8_t>& rgb) {
  const int w = gl_->width, h = gl_->height;
  const double f = (w / 2.0) / std::tan(config_.hfovDeg * M_PI / 360.0);
  mjtNum vel[6] = {0, 0, 0, 0, 0, 0};  // the camera's angular (then linear) velocity in its own frame
  if (config_.blurExposure > 0 || config_.rollingShutter > 0) mj_objectVelocity(m, d, mjOBJ_CAMERA, camId, vel, 1);
  // The rows are read one after another while the head turns (the V3's sensor has no global shutter).
  rollingShutter(rgb, scratch_, w, h, f, vel[0], vel[1], config_.rollingShutter);
  if (config_.blurExposure > 0) {
    // The image smears by the angle the camera turns during the exposure: rotation about the
    // camera's up axis moves the image sideways, about its right axis up and down.
    const int blurX = static_cast<int>(std::lround(f * std::fabs(vel[1]) * config_.blurExposure));
    const int blurY = static_cast<int>(std::lround(f * std::fabs(vel[0]) * config_.blurExposure));
    boxBlur(rgb, scratch_, w, h, std::min(blurX, w / 4), true);
    boxBlur(rgb, scratch_, w, h, std::min(blurY, h / 4), false);
  }
  if (config_.brightnessDrift > 0) {
    std::normal_distribution<double> step(0, config_.brightnessDrift);
    gain_ = std::clamp(gain_ + step(rng_), 0.7, 1.3);
    const int g16 = static_cast<int>(gain_ * 65536);
    for (std::uint8_t& v : rgb) v = static_cast<std::uint8_t>(std::min(255, (v * g16) >> 16));
  }
}

void CameraRenderer::applyYuvEffects(std::vector<std::uint8_t>& yuyv) {
  if (config_.whiteBalanceDrift > 0) {
    std::normal_distribution<double> step(0, config_.whiteBalanceDrift);
    uOffset_ = std::clamp(uOffset_ + step(rng_), -20.0, 20.0);
    vOffset_ = std::clamp(vOffset_ + step(rng_), -20.0, 20.0);
    const int du = static_cast<int>(std::lround(uOffset_)), dv = static_cast<int>(std::lround(vOffset_));
    for (std::size_t i = 0; i + 3 < yuyv.size(); i += 4) {
      yuyv[i + 1] = static_cast<std::uint8_t>(std::clamp(yuyv[i + 1] + du, 0, 255));
      yuyv[i + 3] = static_cast<std::uint8_t>(std::clamp(yuyv[i + 3] + dv, 0, 255));
    }
  }
  if (config_.noiseSigma > 0) {
    // Gaussian samples from a table indexed by a fast generator: a fresh normal draw per byte
    // would cost more than the rendering.
    static constexpr std::size_t TABLE = 4096;
    std::vector<int> table(TABLE);
    std::normal_distribution<double> n(0, config_.noiseSigma);
    for (int& t : table) t = static_cast<int>(std::lround(n(rng_)));
    rsrandom::XorShift32 x{static_cast<std::uint32_t>(rng_()) | 1u};
    for (std::uint8_t& v : yuyv) v = static_cast<std::uint8_t>(std::clamp(v + table[x.next() & (TABLE - 1)], 0, 255));
  }
}

YuvFrame CameraRenderer::render(const mjModel* m, mjData* d, int camId, std::int64_t timestampUs) {
  renderRgb(m, d, camId, rgb_);
  applyEffects(m, d, camId, rgb_);
  YuvFrame f;
  f.width = gl_->width;
  f.height = gl_->height;
  f.timestampUs = timestampUs;
  f.yuyv.resize(static_cast<std::size_t>(f.width) * f.height * 2);
  rgbToYuyv(rgb_.data(), f.width, f.height, f.yuyv.data());
  applyYuvEffects(f.yuyv);
  return f;
}

}  // namespace sim
