// The targets (emit.hpp): the one registration of each, and what every target
// shares: choosing one, writing its files.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "kinegen/codegen/enum_words.hpp"
#include "kinegen/core/atomic_file.hpp"
#include "kinegen/core/file_error.hpp"
#include "kinegen/generator/emit.hpp"

namespace kinegen::gen {

// Each target's generator, in its own file (emit.cpp: cpp; emit_c.cpp: c, cpp-standalone).
GeneratedFiles generate_cpp(const ChainModel& model, const TargetOptions& options);
GeneratedFiles generate_c(const ChainModel& model, const TargetOptions& options);
GeneratedFiles generate_cpp_standalone(const ChainModel& model, const TargetOptions& options);

const std::vector<Target>& targets() {
  static const std::vector<Target> list = {
      {"cpp", "<name>.hpp (C++17, Eigen and the kinegen/codegen headers), <name>.mjs and manifest.json", false, generate_cpp},
      {"c", "<name>.h and <name>.c (C99, nothing beyond <math.h>; --scalar double or float)", true, generate_c},
      {"cpp-standalone", "<name>_standalone.hpp (one C++17 header, nothing else; --scalar double or float)", true,
       generate_cpp_standalone},
  };
  return list;
}

const Target& find_target(const std::string& name) {
  std::string names;
  for (const Target& t : targets()) {
    if (name == t.name) return t;
    names += std::string(names.empty() ? "" : ", ") + t.name;
  }
  throw std::invalid_argument("--target: unknown target '" + name + "' (expected one of " + names + ")");
}

namespace {

constexpr EnumWords<ScalarType, 2> kScalarTypes = {{{ScalarType::Double, "double"}, {ScalarType::Float, "float"}}};

}  // namespace

const char* to_string(ScalarType scalar) { return word_of(kScalarTypes, scalar); }
std::optional<ScalarType> scalar_type_from_string(const std::string& word) { return value_of(kScalarTypes, word); }

ScalarType scalar_type_option(const std::string& text) {
  const std::optional<ScalarType> scalar = scalar_type_from_string(text);
  if (!scalar) throw std::invalid_argument("--scalar: unknown type '" + text + "' (expected double or float)");
  return *scalar;
}

const std::string& GeneratedFiles::content(const std::string& path) const {
  for (const GeneratedFile& f : files) {
    if (f.path == path) return f.content;
  }
  throw std::out_of_range("generator: no generated file " + path);
}

GeneratedFiles generate(const ChainModel& model, const std::string& target, const TargetOptions& options) {
  const Target& t = find_target(target);
  if (!t.has_scalar && options.scalar != ScalarType::Double) {
    throw std::invalid_argument(std::string("--scalar ") + to_string(options.scalar) + ": the target " + t.name +
                                " has no scalar type to choose (" + t.description + ")");
  }
  return t.generate(model, options);
}

GeneratedFiles generate(const ChainModel& model, const std::string& source_file) {
  TargetOptions options;
  options.source_file = source_file;
  return generate(model, targets().front().name, options);
}

namespace {
// Unchanged content is not rewritten (keeps timestamps, so nothing rebuilds).
void write_if_changed(const std::filesystem::path& path, const std::string& content) {
  {
    std::ifstream existing(path, std::ios::binary);
    if (existing) {
      std::stringstream buffer;
      buffer << existing.rdbuf();
      if (buffer.str() == content) return;
    }
  }
  write_file_atomically(path.string(), content);
}
}  // namespace

void write_generated(const GeneratedFiles& files, const std::string& out_dir) {
  const std::filesystem::path out(out_dir);
  make_output_directory(out_dir);  // --out DIR, made when its parent exists; then the files' directories in it
  std::vector<std::string> paths;
  for (const GeneratedFile& f : files.files) {
    if ((out / f.path).parent_path() != out) make_output_directory((out / f.path).parent_path().string());
    paths.push_back((out / f.path).string());
  }
  check_writable(paths);  // all or none: a target in the way of one is refused before any is written
  for (const GeneratedFile& f : files.files) write_if_changed(out / f.path, f.content);
}

}  // namespace kinegen::gen
