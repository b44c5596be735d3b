#include "mmocap/io/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

#include <fcntl.h>
#include <unistd.h>

#include "mmocap/core/error.hpp"

namespace mmocap {

void check_can_write(const std::string& path, bool overwrite) {
  std::error_code ec;
  const auto status = std::filesystem::symlink_status(path, ec);
  if (!std::filesystem::exists(status)) return;
  if (!std::filesystem::is_regular_file(status)) {
    fail_input(path, 0, "exists and is not a regular file (a device, folder, link or pipe): it is never replaced");
  }
  if (!overwrite) fail_input(path, 0, "exists already; pass --force to replace it");
}

std::string create_temporary_beside(const std::string& path) {
  // Same folder, so that the final rename stays on one file system; a short name, so that any target name the
  // file system allows also works for its temporary. Mode 0666 (less the umask), as fopen would create it.
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const std::string prefix = (dir.empty() ? std::string() : dir.string() + "/") + ".mmocap-" +
                             std::to_string(::getpid()) + "-";
  std::random_device random;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string candidate = fmt::format("{}{:08x}", prefix, random());
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return candidate;
    }
    if (errno != EEXIST) break;
  }
  fail_input(path, 0, std::string("cannot create a temporary file beside it: ") + std::strerror(errno));
}

OutputFile::OutputFile(std::string path, bool overwrite) : path_(std::move(path)) {
  check_can_write(path_, overwrite);
  temp_path_ = create_temporary_beside(path_);
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    const int error = errno;
    std::remove(temp_path_.c_str());
    fail_input(path_, 0, std::string("cannot create: ") + std::strerror(error));
  }
}

OutputFile::~OutputFile() {
  if (file_ != nullptr) std::fclose(file_);
  if (!committed_) std::remove(temp_path_.c_str());
}

void OutputFile::flush() {
  if (buffer_.size() == 0) return;
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    fail_input(path_, 0, std::string("write failed: ") + std::strerror(errno));
  }
  buffer_.clear();
}

void OutputFile::commit() {
  flush();
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) fail_input(path_, 0, std::string("write failed: ") + std::strerror(errno));
  std::error_code ec;
  std::filesystem::rename(temp_path_, path_, ec);
  if (ec) fail_input(path_, 0, "cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

}  // namespace mmocap
