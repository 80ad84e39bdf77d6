#pragma once
// Helpers for the CLI tests: run the built `texgen` in a scratch folder, read what it wrote.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace texgen::cli::testing {

/// What one run of the program did.
struct RunResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr

  /// The lines of stderr (without their newlines).
  std::vector<std::string> error_lines() const {
    std::vector<std::string> lines;
    std::istringstream stream(err);
    for (std::string line; std::getline(stream, line);) {
      lines.push_back(line);
    }
    return lines;
  }
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

inline nlohmann::json read_json(const std::filesystem::path& path) {
  return nlohmann::json::parse(read_text(path));
}

/// Single-quotes `text` for /bin/sh.
inline std::string quoted(const std::string& text) {
  std::string result = "'";
  for (const char c : text) {
    result += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return result + "'";
}

/// A scratch folder: `work()` is the program's working directory (and nothing but the
/// program and the test write there); captured output goes beside it.
class Sandbox {
 public:
  Sandbox() {
    static std::atomic<int> counter{0};
    root_ =
        std::filesystem::temp_directory_path() / ("texgen_cli_test_" + std::to_string(getpid()) +
                                                  "_" + std::to_string(counter.fetch_add(1)));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_ / "work");
  }
  ~Sandbox() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  Sandbox(const Sandbox&) = delete;
  Sandbox& operator=(const Sandbox&) = delete;

  std::filesystem::path work() const { return root_ / "work"; }

  /// Runs `texgen <arguments>` (already shell-quoted where needed) in work().
  RunResult run(const std::string& arguments) const {
    const std::filesystem::path out = root_ / "stdout.txt";
    const std::filesystem::path err = root_ / "stderr.txt";
    const std::string command = "cd " + quoted(work().string()) + " && " + quoted(TEXGEN_EXE) +
                                " " + arguments + " >" + quoted(out.string()) + " 2>" +
                                quoted(err.string());
    const int status = std::system(command.c_str());
    RunResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(out);
    result.err = read_text(err);
    return result;
  }

  /// Writes `text` to work()/name.
  std::filesystem::path write_file(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = work() / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  /// Every path under work() (hidden ones included), relative, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(work())) {
      names.push_back(std::filesystem::relative(entry.path(), work()).string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path root_;
};

/// Runs `arguments` in `sandbox` and checks the error contract (non-zero exit, one stderr
/// line starting "texgen: ", nothing written); returns the error line.
inline std::string expect_refused(const Sandbox& sandbox, const std::string& arguments) {
  const std::vector<std::string> before = sandbox.entries();
  const RunResult result = sandbox.run(arguments);
  EXPECT_NE(result.exit_code, 0) << arguments;
  const std::vector<std::string> lines = result.error_lines();
  EXPECT_EQ(lines.size(), 1u) << arguments << "\nstderr:\n" << result.err;
  EXPECT_EQ(result.err.rfind("texgen: ", 0), 0u) << arguments << "\nstderr:\n" << result.err;
  EXPECT_EQ(sandbox.entries(), before) << arguments << ": something was written";
  return lines.empty() ? std::string() : lines.front();
}

/// A decoded image file.
struct DecodedImage {
  std::string format;
  OIIO::ImageSpec spec;
  std::vector<float> values;  ///< integer formats normalised to [0,1]
};

inline DecodedImage decode(const std::filesystem::path& path) {
  auto input = OIIO::ImageInput::open(path.string());
  if (!input) {
    ADD_FAILURE() << "cannot open " << path << ": " << OIIO::geterror();
    return {};
  }
  DecodedImage image{input->format_name(), input->spec(), {}};
  image.values.resize(image.spec.image_pixels() * static_cast<std::size_t>(image.spec.nchannels));
  EXPECT_TRUE(
      input->read_image(0, 0, 0, image.spec.nchannels, OIIO::TypeDesc::FLOAT, image.values.data()));
  return image;
}

/// The values of `image` in the rectangle x0..x0+w, y0..y0+h.
inline std::vector<float> crop(const DecodedImage& image, int x0, int y0, int w, int h) {
  const int width = image.spec.width;
  const int channels = image.spec.nchannels;
  std::vector<float> values;
  for (int y = y0; y < y0 + h; ++y) {
    for (int x = x0; x < x0 + w; ++x) {
      for (int c = 0; c < channels; ++c) {
        values.push_back(image.values[static_cast<std::size_t>((y * width + x) * channels + c)]);
      }
    }
  }
  return values;
}

/// The four image files of a texture set, by suffix.
inline const std::vector<std::string>& map_suffixes() {
  static const std::vector<std::string> suffixes{"_basecolor.png", "_height.png", "_normal.png",
                                                 "_displacement.exr"};
  return suffixes;
}

}  // namespace texgen::cli::testing
