#include "mmocap/report/figure_files.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <vector>

#include "mmocap/core/error.hpp"
#include "mmocap/io/output_file.hpp"

extern char** environ;

namespace mmocap::report {

void write_svg(const svg::Figure& figure, const std::string& path, bool overwrite) {
  OutputFile out(path, overwrite);
  out.write(svg::render(figure, true));
  out.commit();
}

std::optional<std::string> find_png_converter() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    rest = colon == std::string_view::npos ? std::string_view{} : rest.substr(colon + 1);
    if (dir.empty()) continue;
    const std::string candidate = std::string(dir) + "/rsvg-convert";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

std::string png_path_for(const std::string& svg_path) {
  std::filesystem::path p(svg_path);
  p.replace_extension(".png");
  return p.string();
}

void convert_svg_to_png(const std::string& converter, const std::string& svg_path, const std::string& png_path,
                        bool overwrite, int dpi) {
  check_can_write(png_path, overwrite);
  const std::string partial = create_temporary_beside(png_path);
  const std::string dpi_text = std::to_string(dpi);
  std::vector<std::string> args = {converter, "-f", "png", "-d", dpi_text, "-p", dpi_text, "-b", "white",
                                   "-o", partial, svg_path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  std::error_code ec;
  if (::posix_spawn(&pid, converter.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    std::filesystem::remove(partial, ec);
    fail_input(png_path, 0, "cannot run " + converter);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::filesystem::remove(partial, ec);
    fail_input(png_path, 0, converter + " failed to convert " + svg_path);
  }
  std::filesystem::rename(partial, png_path, ec);
  if (ec) {
    std::filesystem::remove(partial, ec);
    fail_input(png_path, 0, "cannot move the finished file into place: " + ec.message());
  }
}

std::vector<std::string> write_figure_files(const svg::Figure& figure, const std::string& svg_path, bool overwrite,
                                            bool png) {
  const auto converter = png ? find_png_converter() : std::nullopt;
  const std::string png_path = png_path_for(svg_path);
  check_can_write(svg_path, overwrite);
  if (converter) check_can_write(png_path, overwrite);
  write_svg(figure, svg_path, overwrite);
  std::vector<std::string> written{svg_path};
  if (converter) {
    convert_svg_to_png(*converter, svg_path, png_path, overwrite);
    written.push_back(png_path);
  }
  return written;
}

}  // namespace mmocap::report
