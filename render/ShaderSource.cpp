#include "render/ShaderSource.h"

#include <QFile>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "render/ShaderBindings.h"

namespace diaphane::render {
namespace {

std::string readResource(const std::string& path) {
  QFile file(QString::fromStdString(":/shaders/" + path));
  if (!file.open(QIODevice::ReadOnly)) throw std::runtime_error("missing shader source " + path);
  return file.readAll().toStdString();
}

void expand(const std::string& text, std::set<std::string>& included, std::ostringstream& out) {
  static const std::regex includeLine(R"re(^\s*#include\s+"([^"]+)"\s*$)re");
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch match;
    if (!std::regex_match(line, match, includeLine)) {
      out << line << '\n';
      continue;
    }
    const std::string name = match[1].str();
    if (included.insert(name).second) expand(readResource("snippets/" + name), included, out);
  }
}

}  // namespace

std::string ShaderSource::load(const std::string& name, const std::vector<std::string>& defines) {
  return fromText(readResource(name), defines);
}

std::string ShaderSource::fromText(const std::string& text,
                                   const std::vector<std::string>& defines) {
  std::ostringstream out;
  out << "#version 450 core\n";
  for (const ShaderBinding& binding : ShaderBindings::kDefines) {
    out << "#define " << binding.define << ' ' << binding.point << '\n';
  }
  for (const std::string& define : defines) out << "#define " << define << '\n';
  std::set<std::string> included;
  expand(text, included, out);
  return out.str();
}

}  // namespace diaphane::render
