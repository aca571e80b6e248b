#include "perception/vision/camera/NaoCamera.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>

#include "utils/time.hpp"

namespace vision {

namespace {

constexpr int NUM_BUFFERS = 4;  // [C] NUM_FRAME_BUFFERS

int xioctl(int fd, unsigned long req, void* arg) {
  int r;
  do r = ioctl(fd, req, arg);
  while (r == -1 && errno == EINTR);
  return r;
}

}  // namespace

struct NaoCamera::Device {
  std::string path;
  int fd = -1;
  std::array<void*, NUM_BUFFERS> mem{};
  std::array<std::size_t, NUM_BUFFERS> len{};
  int numBuffers = 0;
  int held = -1;  // the buffer the last frame points into, re-queued on the next read
  bool streaming = false;

  [[noreturn]] void fail(const std::string& step) const {
    throw CameraError("camera " + path + ": " + step + ": " + std::strerror(errno));
  }

  ~Device() {
    if (fd < 0) return;
    if (streaming) {
      v4l2_buf_type t = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      xioctl(fd, VIDIOC_STREAMOFF, &t);
    }
    for (int i = 0; i < numBuffers; ++i)
      if (mem[static_cast<std::size_t>(i)] && mem[static_cast<std::size_t>(i)] != MAP_FAILED) munmap(mem[static_cast<std::size_t>(i)], len[static_cast<std::size_t>(i)]);
    close(fd);
  }

  void open(int width, int height, int fps, const CameraSettings& settings) {
    fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) fail("open");
    v4l2_capability cap{};
    if (xioctl(fd, VIDIOC_QUERYCAP, &cap) < 0) fail("VIDIOC_QUERYCAP (not a V4L2 device?)");
    if (!(cap.capabilities & V4L2_CAP_VIDEO_CAPTURE) || !(cap.capabilities & V4L2_CAP_STREAMING)) {
      errno = ENODEV;
      fail("no video capture with streaming I/O");
    }
    v4l2_format fmt{};
    fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    fmt.fmt.pix.width = static_cast<std::uint32_t>(width);
    fmt.fmt.pix.height = static_cast<std::uint32_t>(height);
    fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
    fmt.fmt.pix.field = V4L2_FIELD_NONE;
    if (xioctl(fd, VIDIOC_S_FMT, &fmt) < 0) fail("VIDIOC_S_FMT YUYV");
    if (fmt.fmt.pix.pixelformat != V4L2_PIX_FMT_YUYV || fmt.fmt.pix.width != static_cast<std::uint32_t>(width) ||
        fmt.fmt.pix.height != static_cast<std::uint32_t>(height) || fmt.fmt.pix.bytesperline != 2u * static_cast<std::uint32_t>(width)) {
      errno = EINVAL;
      fail("the driver gave " + std::to_string(fmt.fmt.pix.width) + "x" + std::to_string(fmt.fmt.pix.height) +
           " (" + std::to_string(fmt.fmt.pix.bytesperline) + " bytes a row), not packed YUYV " +
           std::to_string(width) + "x" + std::to_string(height));
    }
    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    parm.parm.capture.timeperframe = {1, static_cast<std::uint32_t>(fps)};
    if (xioctl(fd, VIDIOC_S_PARM, &parm) < 0) fail("VIDIOC_S_PARM " + std::to_string(fps) + " fps");
    for (const auto& [id, value] : settings.controls()) {
      v4l2_control c{id, value};
      if (xioctl(fd, VIDIOC_S_CTRL, &c) < 0) fail("VIDIOC_S_CTRL id 0x" + [&] {
          char b[16];
          std::snprintf(b, sizeof b, "%x", id);
          return std::string(b);
        }() + " = " + std::to_string(value));
    }
    v4l2_requestbuffers req{};
    req.count = NUM_BUFFERS;
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    if (xioctl(fd, VIDIOC_REQBUFS, &req) < 0) fail("VIDIOC_REQBUFS");
    if (req.count < 2) {
      errno = ENOMEM;
      fail("fewer than 2 buffers");
    }
    numBuffers = static_cast<int>(std::min<std::uint32_t>(req.count, NUM_BUFFERS));
    for (int i = 0; i < numBuffers; ++i) {
      v4l2_buffer b{};
      b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      b.memory = V4L2_MEMORY_MMAP;
      b.index = static_cast<std::uint32_t>(i);
      if (xioctl(fd, VIDIOC_QUERYBUF, &b) < 0) fail("VIDIOC_QUERYBUF");
      len[static_cast<std::size_t>(i)] = b.length;
      mem[static_cast<std::size_t>(i)] = mmap(nullptr, b.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, b.m.offset);
      if (mem[static_cast<std::size_t>(i)] == MAP_FAILED) fail("mmap");
      if (xioctl(fd, VIDIOC_QBUF, &b) < 0) fail("VIDIOC_QBUF");
    }
    v4l2_buf_type t = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(fd, VIDIOC_STREAMON, &t) < 0) fail("VIDIOC_STREAMON");
    streaming = true;
  }
};

NaoCamera::NaoCamera(std::string top, std::string bottom, const CameraSettings& settings, int width,
                     int height, int fps)
    : paths_{std::move(top), std::move(bottom)}, settings_(settings), width_(width), height_(height), fps_(fps) {
  // Fail at start-up, not at the first frame: open the top camera now.
  device(kinematics::Camera::Top);
}

NaoCamera::~NaoCamera() = default;

NaoCamera::Device& NaoCamera::device(kinematics::Camera which) {
  auto& d = devices_[static_cast<std::size_t>(which)];
  if (!d) {
    auto nd = std::make_unique<Device>();
    nd->path = paths_[static_cast<std::size_t>(which)];
    nd->open(width_, height_, fps_, settings_);
    d = std::move(nd);
  }
  return *d;
}

void NaoCamera::select(kinematics::Camera which) {
  device(which);
  selected_ = which;
}

std::string NaoCamera::setControl(kinematics::Camera which, std::uint32_t id, std::int32_t value) {
  std::unique_lock<std::mutex> lock(pendingMutex_);
  if (pending_.size() >= 64) return "64 camera controls are already waiting for the next frame";
  const std::uint64_t seq = ++nextSeq_;
  pending_.push_back({which, id, value, seq});
  if (!applied_.wait_for(lock, std::chrono::milliseconds(200), [&] { return results_.count(seq) > 0; }))
    return "";  // still queued: set with a coming frame
  const std::string r = results_[seq];
  results_.erase(seq);
  return r;
}

void NaoCamera::applyPending() {
  std::vector<Pending> now;
  {
    std::lock_guard<std::mutex> lock(pendingMutex_);
    if (pending_.empty()) return;
    now.swap(pending_);
  }
  std::vector<Pending> later;  // for a camera not opened yet: when it is
  std::vector<std::pair<std::uint64_t, std::string>> done;
  for (const Pending& p : now) {
    const auto& d = devices_[static_cast<std::size_t>(p.which)];
    if (!d) {
      later.push_back(p);
      continue;
    }
    v4l2_control c{p.id, p.value};
    std::string r;
    if (xioctl(d->fd, VIDIOC_S_CTRL, &c) < 0) {
      char id[16];
      std::snprintf(id, sizeof id, "%x", p.id);
      r = "camera " + d->path + ": VIDIOC_S_CTRL id 0x" + id + " = " + std::to_string(p.value) + ": " +
          std::strerror(errno);
    }
    done.emplace_back(p.seq, std::move(r));
  }
  {
    std::lock_guard<std::mutex> lock(pendingMutex_);
    pending_.insert(pending_.begin(), later.begin(), later.end());
    if (results_.size() > 64) results_.clear();  // answers nobody waited for (timed out)
    for (auto& [seq, r] : done) results_[seq] = std::move(r);
  }
  applied_.notify_all();
}

CameraFrame NaoCamera::read() {
  applyPending();
  Device& d = device(selected_);
  if (d.held >= 0) {  // hand the previous frame's buffer back to the driver
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = static_cast<std::uint32_t>(d.held);
    if (xioctl(d.fd, VIDIOC_QBUF, &b) < 0) d.fail("VIDIOC_QBUF");
    d.held = -1;
  }
  pollfd p{d.fd, POLLIN, 0};
  const int r = poll(&p, 1, 1000);
  if (r == 0) {
    errno = ETIMEDOUT;
    d.fail("no frame within 1 s");
  }
  if (r < 0) d.fail("poll");
  v4l2_buffer b{};
  b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  b.memory = V4L2_MEMORY_MMAP;
  if (xioctl(d.fd, VIDIOC_DQBUF, &b) < 0) d.fail("VIDIOC_DQBUF");
  d.held = static_cast<int>(b.index);
  CameraFrame f;
  f.yuyv = static_cast<const std::uint8_t*>(d.mem[b.index]);
  f.width = width_;
  f.height = height_;
  // V4L2 stamps frames on CLOCK_MONOTONIC when the driver says so; otherwise use now.
  f.timestampUs = (b.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC
                      ? static_cast<std::int64_t>(b.timestamp.tv_sec) * 1000000 + b.timestamp.tv_usec
                      : rstime::nowUs();
  f.which = selected_;
  return f;
}

}  // namespace vision
