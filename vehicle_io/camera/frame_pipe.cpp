#include "vehicle_io/camera/frame_pipe.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

namespace sp::io {
namespace {

bool write_all(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

bool read_all(int fd, void* data, std::size_t n) {
  auto* p = static_cast<unsigned char*>(data);
  while (n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return true;
}

template <typename T>
void put(unsigned char*& p, T v) {
  std::memcpy(p, &v, sizeof v);  // the project targets little-endian hosts (x86-64, arm64)
  p += sizeof v;
}
template <typename T>
T get(const unsigned char*& p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  p += sizeof v;
  return v;
}

constexpr std::size_t kHeader = 4 + 8 + 8 + 4 + 4;

}  // namespace

FramePipeWriter::FramePipeWriter(const std::string& path) {
  std::signal(SIGPIPE, SIG_IGN);  // a reader that went away is an EPIPE, not a kill
  fd_ = ::open(path.c_str(), O_WRONLY);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open frame pipe for writing: " + std::strerror(errno));
}

FramePipeWriter::~FramePipeWriter() {
  if (fd_ >= 0) ::close(fd_);
}

bool FramePipeWriter::write(const cv::Mat& bgr, std::uint64_t sequence, double stamp_s) {
  if (bgr.type() != CV_8UC3 || !bgr.isContinuous()) return false;
  unsigned char header[kHeader];
  unsigned char* p = header;
  std::memcpy(p, "SPF1", 4);
  p += 4;
  put<std::uint64_t>(p, sequence);
  put<double>(p, stamp_s);
  put<std::uint32_t>(p, static_cast<std::uint32_t>(bgr.cols));
  put<std::uint32_t>(p, static_cast<std::uint32_t>(bgr.rows));
  return write_all(fd_, header, kHeader) && write_all(fd_, bgr.data, bgr.total() * 3);
}

FramePipeSource::FramePipeSource(const std::string& path) {
  fd_ = ::open(path.c_str(), O_RDONLY);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open frame pipe for reading: " + std::strerror(errno));
}

FramePipeSource::~FramePipeSource() {
  if (fd_ >= 0) ::close(fd_);
}

std::optional<Frame> FramePipeSource::next() {
  unsigned char header[kHeader];
  if (!read_all(fd_, header, kHeader)) return std::nullopt;
  if (std::memcmp(header, "SPF1", 4) != 0) {
    ++stats_.read_failures;
    return std::nullopt;
  }
  const unsigned char* p = header + 4;
  Frame f;
  f.seq = get<std::uint64_t>(p);
  f.stamp_s = get<double>(p);
  const auto w = get<std::uint32_t>(p), h = get<std::uint32_t>(p);
  if (w == 0 || h == 0 || w > kFramePipeMaxSide || h > kFramePipeMaxSide) {
    ++stats_.read_failures;
    return std::nullopt;
  }
  f.bgr.create(static_cast<int>(h), static_cast<int>(w), CV_8UC3);
  if (!read_all(fd_, f.bgr.data, f.bgr.total() * 3)) return std::nullopt;
  ++stats_.delivered;
  return f;
}

}  // namespace sp::io
