#include "kernel/geometry/stl_reader.hpp"

#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "kernel/common/input_error.hpp"

namespace demcal::geometry {
namespace {

using Soup = std::vector<std::array<Vec3, 3>>;

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kPrefixBytes = 84;  // header + uint32 triangle count
constexpr std::size_t kFacetBytes = 50;   // 12 floats + uint16 attribute

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(path + ": " + what);
}

struct CloseFile {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, CloseFile>;

std::string read_whole_file(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) fail(path, std::string("cannot open file: ") + std::strerror(errno));
  std::string data;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) data.append(buffer, got);
  if (std::ferror(f.get())) fail(path, std::string("cannot read file: ") + std::strerror(errno));
  return data;
}

// STL is little-endian whatever the host is.
std::uint32_t get_u32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

void put_u32(std::uint32_t v, unsigned char* p) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>(v >> (8 * i));
}

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

Soup parse_binary(const std::string& path, const std::string& data, double scale) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::uint32_t n = get_u32(bytes + kHeaderBytes);
  Soup soup(n);
  for (std::uint32_t t = 0; t < n; ++t) {
    const unsigned char* facet = bytes + kPrefixBytes + kFacetBytes * static_cast<std::size_t>(t);
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) {
        // Skip the facet normal (3 floats).
        const double x =
            scale * static_cast<double>(std::bit_cast<float>(get_u32(facet + 4 * (3 + 3 * k + a))));
        if (!std::isfinite(x))
          fail(path, "triangle " + std::to_string(t) + ": vertex coordinate is not finite");
        soup[t][k][a] = x;
      }
  }
  return soup;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// Whole token as a double; accepts a leading '+', which from_chars does not, but exporters write.
bool parse_number(std::string_view token, double& value) {
  if (token.size() > 1 && token[0] == '+') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && end == token.data() + token.size();
}

// The non-blank lines of an ASCII STL, split into whitespace-separated tokens.
class Lines {
 public:
  static constexpr int kMaxTokens = 5;  // "facet normal nx ny nz" is the longest line we look into

  explicit Lines(std::string_view text) : text_(text) {}

  // Advances to the next non-blank line; false at the end of the text.
  bool next() {
    while (pos_ < text_.size()) {
      const std::size_t eol = std::min(text_.find('\n', pos_), text_.size());
      const std::string_view line = text_.substr(pos_, eol - pos_);
      pos_ = eol + 1;
      ++line_no_;
      count_ = 0;
      std::size_t i = 0;
      while (true) {
        while (i < line.size() && is_space(line[i])) ++i;
        if (i == line.size()) break;
        const std::size_t start = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (count_ < kMaxTokens) tokens_[count_] = line.substr(start, i - start);
        ++count_;
      }
      if (count_ > 0) return true;
    }
    return false;
  }

  int count() const { return count_; }
  bool keyword(int i, std::string_view word) const {
    return i < count_ && i < kMaxTokens && iequals(tokens_[i], word);
  }
  // The line is exactly the word w0 (and w1, if given).
  bool exactly(std::string_view w0, std::string_view w1 = {}) const {
    return w1.empty() ? count_ == 1 && keyword(0, w0) : count_ == 2 && keyword(0, w0) && keyword(1, w1);
  }
  // Tokens first .. first + 2 read as numbers into v.
  bool triple(int first, Vec3& v) const {
    for (int a = 0; a < 3; ++a)
      if (first + a >= std::min(count_, kMaxTokens) || !parse_number(tokens_[first + a], v[a])) return false;
    return true;
  }
  std::string where() const { return "line " + std::to_string(line_no_) + ": "; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_no_ = 0;
  int count_ = 0;
  std::array<std::string_view, kMaxTokens> tokens_{};
};

Soup parse_ascii(const std::string& path, std::string_view text, double scale) {
  Lines lines(text);
  lines.next();  // "solid [name]", checked by the caller
  Soup soup;
  auto expect = [&](std::string_view w0, std::string_view w1, const char* wanted) {
    if (!lines.next()) fail(path, std::string("unexpected end of file: expected '") + wanted + "'");
    if (!lines.exactly(w0, w1)) fail(path, lines.where() + "expected '" + wanted + "'");
  };
  for (;;) {
    if (!lines.next()) fail(path, "unexpected end of file: expected 'endsolid'");
    if (lines.keyword(0, "endsolid")) {
      // Some exporters write several solids into one file.
      if (!lines.next()) break;
      if (!lines.keyword(0, "solid")) fail(path, lines.where() + "expected 'solid' or the end of the file");
      continue;
    }
    Vec3 ignored_normal;
    if (!(lines.count() == 5 && lines.keyword(0, "facet") && lines.keyword(1, "normal") &&
          lines.triple(2, ignored_normal)))
      fail(path, lines.where() + "expected 'facet normal nx ny nz' or 'endsolid'");
    expect("outer", "loop", "outer loop");
    std::array<Vec3, 3> tri;
    for (Vec3& v : tri) {
      if (!lines.next()) fail(path, "unexpected end of file: expected 'vertex x y z'");
      if (!(lines.count() == 4 && lines.keyword(0, "vertex") && lines.triple(1, v)))
        fail(path, lines.where() + "expected 'vertex x y z'");
      v *= scale;
      if (!v.allFinite()) fail(path, lines.where() + "vertex coordinate is not finite");
    }
    expect("endloop", {}, "endloop");
    expect("endfacet", {}, "endfacet");
    soup.push_back(tri);
  }
  return soup;
}

// "solid" as the first word, after optional whitespace and a UTF-8 byte order mark.
bool starts_with_solid(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::size_t i = 0;
  while (i < text.size() && is_space(text[i])) ++i;
  text.remove_prefix(i);
  return text.size() >= 5 && iequals(text.substr(0, 5), "solid") && (text.size() == 5 || is_space(text[5]));
}

Soup parse(const std::string& path, const std::string& data, double scale) {
  const std::size_t size = data.size();
  if (size == 0) fail(path, "empty file");
  std::uint64_t announced = 0;
  if (size >= kPrefixBytes) {
    announced = get_u32(reinterpret_cast<const unsigned char*>(data.data()) + kHeaderBytes);
    if (kPrefixBytes + kFacetBytes * announced == size) return parse_binary(path, data, scale);
  }
  // Text never holds a NUL byte; a binary file does (in its count or its float zeros) almost surely.
  const bool text = std::memchr(data.data(), '\0', size) == nullptr;
  if (text) {
    if (starts_with_solid(data)) return parse_ascii(path, data, scale);
    fail(path, "not an STL file: neither a binary STL (size does not match) nor text starting with 'solid'");
  }
  if (size < kPrefixBytes)
    fail(path, "truncated binary STL: " + std::to_string(size) + " bytes, less than the 84-byte header");
  const std::uint64_t held = (size - kPrefixBytes) / kFacetBytes;
  if (kPrefixBytes + kFacetBytes * announced > size)
    fail(path, "truncated binary STL: header says " + std::to_string(announced) + " triangles, file holds " +
                   std::to_string(held));
  fail(path, "binary STL: header says " + std::to_string(announced) + " triangles (" +
                 std::to_string(kPrefixBytes + kFacetBytes * announced) + " bytes), file has " +
                 std::to_string(size) + " bytes");
}

}  // namespace

TriangleMesh read_stl(const std::string& path, double scale) {
  if (!(std::isfinite(scale) && scale > 0.0))
    fail(path, "scale must be a finite number > 0, got " + format_number(scale));
  const Soup soup = parse(path, read_whole_file(path), scale);
  if (soup.empty()) fail(path, "no triangles");
  TriangleMesh mesh = TriangleMesh::from_triangles(soup);
  if (mesh.triangles.empty())
    fail(path, "no triangles: all " + std::to_string(soup.size()) + " are degenerate (zero area)");
  return mesh;
}

void write_stl_binary(const std::string& path, const TriangleMesh& mesh) {
  std::vector<unsigned char> bytes(kPrefixBytes + kFacetBytes * mesh.triangles.size(), 0);
  // A header starting with "solid" would make naive readers take the file for ASCII.
  constexpr std::string_view header = "binary STL written by demcal";
  std::memcpy(bytes.data(), header.data(), header.size());
  put_u32(static_cast<std::uint32_t>(mesh.triangles.size()), bytes.data() + kHeaderBytes);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    unsigned char* facet = bytes.data() + kPrefixBytes + kFacetBytes * t;
    auto put_vec = [&](int slot, const Vec3& v) {
      for (int a = 0; a < 3; ++a)
        put_u32(std::bit_cast<std::uint32_t>(static_cast<float>(v[a])), facet + 4 * (3 * slot + a));
    };
    put_vec(0, mesh.face_normals[t]);
    for (int k = 0; k < 3; ++k) put_vec(1 + k, mesh.vertices[mesh.triangles[t][k]]);
  }
  File f(std::fopen(path.c_str(), "wb"));
  if (!f) throw std::runtime_error(path + ": cannot write file: " + std::strerror(errno));
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() || std::fflush(f.get()) != 0)
    throw std::runtime_error(path + ": cannot write file: " + std::strerror(errno));
}

}  // namespace demcal::geometry
