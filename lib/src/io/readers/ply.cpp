// PLY (ASCII, binary little- and big-endian): the "vertex" element's x y z and, when all
// three are there, nx ny nz. Every other property, list and element is skipped (elements
// before the vertices) or not read at all (elements after them).
#include "io/readers/readers.h"

#include "internal/large_buffers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>

namespace featurelines::detail {
namespace {

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

struct TypeName {
  const char* classic;
  const char* sized;
  std::size_t bytes;
};
constexpr std::array<TypeName, 8> kTypes = {{{"char", "int8", 1},
                                             {"uchar", "uint8", 1},
                                             {"short", "int16", 2},
                                             {"ushort", "uint16", 2},
                                             {"int", "int32", 4},
                                             {"uint", "uint32", 4},
                                             {"float", "float32", 4},
                                             {"double", "float64", 8}}};

bool type_of(std::string_view word, Type& type) {
  for (std::size_t i = 0; i < kTypes.size(); ++i)
    if (word == kTypes[i].classic || word == kTypes[i].sized) {
      type = static_cast<Type>(i);
      return true;
    }
  return false;
}

std::size_t size_of(Type t) { return kTypes[static_cast<std::size_t>(t)].bytes; }
const char* name_of(Type t) { return kTypes[static_cast<std::size_t>(t)].sized; }
bool is_integer(Type t) { return t != Type::kFloat32 && t != Type::kFloat64; }

struct Property {
  std::string name;
  bool is_list = false;
  Type type = Type::kFloat32;        // of the value, or of the list items
  Type count_type = Type::kUint8;    // lists only
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
  bool has_lists() const {
    return std::any_of(properties.begin(), properties.end(),
                       [](const Property& p) { return p.is_list; });
  }
  // Bytes of one binary record without lists, or the least a record with lists can take.
  std::uint64_t min_binary_bytes() const {
    std::uint64_t bytes = 0;
    for (const Property& p : properties) bytes += size_of(p.is_list ? p.count_type : p.type);
    return bytes;
  }
};

enum class Format { kAscii, kLittle, kBig };

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
};

// The value of a binary field, as a double (exact for every PLY type).
double decode(const unsigned char* p, Type t, bool swap) {
  unsigned char b[8];
  const std::size_t n = size_of(t);
  if (swap)
    for (std::size_t i = 0; i < n; ++i) b[i] = p[n - 1 - i];
  else
    std::memcpy(b, p, n);
  switch (t) {
    case Type::kInt8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case Type::kUint8: return b[0];
    case Type::kInt16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case Type::kUint16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case Type::kInt32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case Type::kUint32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case Type::kFloat32: { float v; std::memcpy(&v, b, 4); return v; }
    default: { double v; std::memcpy(&v, b, 8); return v; }
  }
}

bool host_is_little() {
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// The header: everything up to "end_header", at most 1 MiB of it.
Header read_header(Input& in) {
  constexpr std::uint64_t kMaxHeader = std::uint64_t(1) << 20;
  std::string_view line;
  if (!in.next_line(line) || line != "ply")
    in.fail("it is not a PLY file (the first line is not 'ply')");
  Header h;
  bool have_format = false;
  std::vector<std::string_view> w;
  std::set<std::string> element_names, property_names;  // property names of the last element
  while (true) {
    if (!in.next_line(line)) in.fail("the header has no 'end_header' line (the file ends first)");
    if (in.position() > kMaxHeader)
      in.fail_line("the header is longer than 1 MiB (no 'end_header'?)");
    split_words(line, w);
    if (w.empty()) continue;
    const std::string_view key = w[0];
    if (key == "end_header") {
      if (w.size() != 1) in.fail_line("'end_header' has words after it");
      break;
    }
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (have_format) in.fail_line("a second 'format' line");
      if (w.size() != 3) in.fail_line("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (w[1] == "ascii") h.format = Format::kAscii;
      else if (w[1] == "binary_little_endian") h.format = Format::kLittle;
      else if (w[1] == "binary_big_endian") h.format = Format::kBig;
      else in.fail_line("unknown format " + quoted(w[1]));
      if (w[2] != "1.0" && w[2] != "1") in.fail_line("unknown PLY version " + quoted(w[2]));
      have_format = true;
    } else if (key == "element") {
      if (w.size() != 3) in.fail_line("expected 'element <name> <count>'");
      Element e;
      e.name = std::string(w[1]);
      if (!parse_count(w[2], e.count))
        in.fail_line("the count of element " + quoted(w[1]) + " is " + quoted(w[2]) +
                     ", not a non-negative integer");
      // Sets, not scans: a 1 MiB header may declare 80,000 elements or properties.
      if (!element_names.insert(e.name).second) in.fail_line("a second element " + quoted(w[1]));
      property_names.clear();
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) in.fail_line("a 'property' line before any 'element' line");
      Property p;
      if (w.size() >= 2 && w[1] == "list") {
        if (w.size() != 5) in.fail_line("expected 'property list <count type> <item type> <name>'");
        if (!type_of(w[2], p.count_type)) in.fail_line("unknown property type " + quoted(w[2]));
        if (!is_integer(p.count_type))
          in.fail_line("the count type of a list must be an integer type, not " + quoted(w[2]));
        if (!type_of(w[3], p.type)) in.fail_line("unknown property type " + quoted(w[3]));
        p.is_list = true;
        p.name = std::string(w[4]);
      } else {
        if (w.size() != 3) in.fail_line("expected 'property <type> <name>'");
        if (!type_of(w[1], p.type)) in.fail_line("unknown property type " + quoted(w[1]));
        p.name = std::string(w[2]);
      }
      Element& e = h.elements.back();
      if (!property_names.insert(p.name).second)
        in.fail_line("property " + quoted(p.name) + " appears twice in element " +
                     quoted(e.name));
      e.properties.push_back(std::move(p));
    } else {
      in.fail_line("unknown header keyword " + quoted(key));
    }
  }
  if (!have_format) in.fail("the header has no 'format' line");
  return h;
}

// Where the vertex element's coordinates and normals are.
struct VertexLayout {
  int field[6] = {-1, -1, -1, -1, -1, -1};  // property index of x y z nx ny nz
  bool normals = false;
};

VertexLayout vertex_layout(const Input& in, const Element& vertex) {
  static const char* const kNames[6] = {"x", "y", "z", "nx", "ny", "nz"};
  VertexLayout layout;
  for (std::size_t i = 0; i < vertex.properties.size(); ++i)
    for (int f = 0; f < 6; ++f)
      if (vertex.properties[i].name == kNames[f]) {
        if (vertex.properties[i].is_list)
          in.fail(std::string("the vertex property '") + kNames[f] + "' is a list, not a number");
        layout.field[f] = static_cast<int>(i);
      }
  for (int f = 0; f < 3; ++f)
    if (layout.field[f] < 0)
      in.fail(std::string("the vertex element has no property '") + kNames[f] + "'");
  layout.normals = layout.field[3] >= 0 && layout.field[4] >= 0 && layout.field[5] >= 0;
  return layout;
}

// ---- ASCII ----------------------------------------------------------------------------

// Skips `e.count` records of an element before the vertices: one line each.
void skip_ascii_element(Input& in, const Element& e) {
  std::string_view line;
  for (std::uint64_t i = 0; i < e.count; ++i) {
    if (!in.next_line(line))
      in.fail("the file ends in element '" + e.name + "' after " + std::to_string(i) + " of its " +
              std::to_string(e.count) + " records (it is truncated)");
  }
}

void read_ascii_vertices(Input& in, const Element& vertex, const VertexLayout& layout,
                         PointCloud& cloud) {
  std::vector<std::string_view> w;
  std::string_view line;
  float values[6] = {0, 0, 0, 0, 0, 0};
  const std::size_t np = vertex.properties.size();
  std::vector<int> roles(np, -1);
  for (int f = 0; f < 6; ++f)
    if (layout.field[f] >= 0 && (f < 3 || layout.normals)) roles[static_cast<std::size_t>(layout.field[f])] = f;
  for (std::uint64_t i = 0; i < vertex.count; ++i) {
    do {
      if (!in.next_line(line))
        in.fail("the file ends after " + std::to_string(i) + " of the " +
                std::to_string(vertex.count) + " vertices its header declares (it is truncated)");
      split_words(line, w);
    } while (w.empty());
    std::size_t t = 0;
    for (std::size_t p = 0; p < np; ++p) {
      const Property& prop = vertex.properties[p];
      if (t >= w.size())
        in.fail_line("expected a value for each of the " + std::to_string(np) +
                     " vertex properties, found " + std::to_string(w.size()) + " values");
      if (prop.is_list) {
        std::uint64_t n = 0;
        if (!parse_count(w[t], n))
          in.fail_line("the length of list '" + prop.name + "' is " + quoted(w[t]) +
                       ", not a non-negative integer");
        ++t;
        if (n > w.size() - t)
          in.fail_line("list '" + prop.name + "' declares " + std::to_string(n) +
                       " items but the line has " + std::to_string(w.size() - t) + " values left");
        for (std::uint64_t k = 0; k < n; ++k, ++t) {
          float ignored;
          const NumberProblem problem = parse_float(w[t], ignored);
          if (problem != NumberProblem::kNone && problem != NumberProblem::kNotFinite)
            in.fail_line(number_message(problem, w[t]));
        }
        continue;
      }
      float v = 0;
      const NumberProblem problem = parse_float(w[t], v);
      const int f = roles[p];
      // Other properties (colours, quality) may hold anything numeric, even nan.
      if (problem != NumberProblem::kNone && (f >= 0 || problem != NumberProblem::kNotFinite))
        in.fail_line(number_message(problem, w[t]));
      if (f >= 0) values[f] = v;
      ++t;
    }
    if (t != w.size())
      in.fail_line("expected " + std::to_string(t) + " values, found " + std::to_string(w.size()));
    cloud.points.emplace_back(values[0], values[1], values[2]);
    if (layout.normals) cloud.normals.emplace_back(values[3], values[4], values[5]);
  }
}

// ---- binary -----------------------------------------------------------------------------

// Reads one record with lists into `record` (scalars only kept at their offsets in
// `scalar_at`); lists are skipped after checking their length against the bytes left.
class BinaryRecords {
 public:
  BinaryRecords(Input& in, const Element& e, bool swap) : in_(in), e_(e), swap_(swap) {
    std::uint64_t offset = 0;
    for (const Property& p : e.properties) {
      offsets_.push_back(offset);
      if (!p.is_list) offset += size_of(p.type);
    }
    record_.resize(static_cast<std::size_t>(std::max<std::uint64_t>(offset, 1)));
  }

  // False at the end of the input (before a complete record).
  bool next() {
    std::size_t at = 0;
    for (const Property& p : e_.properties) {
      if (!p.is_list) {
        const std::size_t n = size_of(p.type);
        if (in_.read(record_.data() + at, n) != n) return false;
        at += n;
        continue;
      }
      unsigned char count_bytes[8];
      const std::size_t cn = size_of(p.count_type);
      if (in_.read(reinterpret_cast<char*>(count_bytes), cn) != cn) return false;
      const double count = decode(count_bytes, p.count_type, swap_);
      if (count < 0)
        in_.fail("a list '" + p.name + "' of element '" + e_.name + "' has the negative length " +
                 std::to_string(static_cast<long long>(count)));
      const std::uint64_t n = static_cast<std::uint64_t>(count);
      if (!fits(n, size_of(p.type), in_.remaining()))
        in_.fail("a list '" + p.name + "' of element '" + e_.name + "' declares " +
                 std::to_string(n) + " items, more than the file holds (it is truncated or corrupt)");
      if (!in_.skip(n * size_of(p.type))) return false;
    }
    return true;
  }
  const unsigned char* field(std::size_t property) const {
    return reinterpret_cast<const unsigned char*>(record_.data()) + offsets_[property];
  }

 private:
  Input& in_;
  const Element& e_;
  bool swap_;
  std::vector<std::uint64_t> offsets_;
  std::vector<char> record_;
};

void skip_binary_element(Input& in, const Element& e, bool swap) {
  if (!e.has_lists()) {
    if (!in.skip(e.count * e.min_binary_bytes()))
      in.fail("the file ends in element '" + e.name + "' (it is truncated)");
    return;
  }
  BinaryRecords records(in, e, swap);
  for (std::uint64_t i = 0; i < e.count; ++i)
    if (!records.next())
      in.fail("the file ends in element '" + e.name + "' after " + std::to_string(i) + " of its " +
              std::to_string(e.count) + " records (it is truncated)");
}

void truncated_vertices(Input& in, std::uint64_t read, std::uint64_t count) {
  in.fail("the file ends after " + std::to_string(read) + " of the " + std::to_string(count) +
          " vertices its header declares (it is truncated)");
}

void read_binary_vertices(Input& in, const Element& vertex, const VertexLayout& layout,
                          bool swap, PointCloud& cloud) {
  const int used = layout.normals ? 6 : 3;
  Type types[6];
  std::uint64_t offsets[6];
  {
    std::uint64_t offset = 0;
    std::vector<std::uint64_t> at;
    for (const Property& p : vertex.properties) {
      at.push_back(offset);
      if (!p.is_list) offset += size_of(p.type);
    }
    for (int f = 0; f < used; ++f) {
      const auto i = static_cast<std::size_t>(layout.field[f]);
      types[f] = vertex.properties[i].type;
      offsets[f] = at[i];
    }
  }
  auto store = [&](const unsigned char* record, std::uint64_t index,
                   const auto& field_at) {
    double v[6];
    for (int f = 0; f < used; ++f) {
      v[f] = decode(field_at(record, f), types[f], swap);
      check_binary_coordinate(in, v[f], f < 3 ? "coordinate" : "normal", index);
    }
    cloud.points.emplace_back(static_cast<float>(v[0]), static_cast<float>(v[1]),
                              static_cast<float>(v[2]));
    if (layout.normals)
      cloud.normals.emplace_back(static_cast<float>(v[3]), static_cast<float>(v[4]),
                                 static_cast<float>(v[5]));
  };
  if (vertex.has_lists()) {
    BinaryRecords records(in, vertex, swap);
    std::vector<std::size_t> property_of(static_cast<std::size_t>(used));
    for (int f = 0; f < used; ++f) property_of[static_cast<std::size_t>(f)] = static_cast<std::size_t>(layout.field[f]);
    for (std::uint64_t i = 0; i < vertex.count; ++i) {
      if (!records.next()) truncated_vertices(in, i, vertex.count);
      store(nullptr, i, [&](const unsigned char*, int f) {
        return records.field(property_of[static_cast<std::size_t>(f)]);
      });
    }
    return;
  }
  // Fixed-size records: a block of them at a time, straight into the arrays (sized by the
  // header, which was checked against the file size).
  const std::size_t stride = static_cast<std::size_t>(vertex.min_binary_bytes());
  const std::size_t n = static_cast<std::size_t>(vertex.count);
  reserve_large(cloud.points, n);
  cloud.points.resize(n);
  if (layout.normals) {
    reserve_large(cloud.normals, n);
    cloud.normals.resize(n);
  }
  // The common case, float32 in the host's order, without the general decode.
  bool plain = !swap;
  for (int f = 0; f < used; ++f) plain = plain && types[f] == Type::kFloat32;
  const std::size_t per_block = std::max<std::size_t>(1, (std::size_t(1) << 20) / stride);
  std::vector<char> block(std::min(per_block, n) * stride);
  std::size_t done = 0;
  while (done < n) {
    const std::size_t want = std::min(per_block, n - done);
    const std::size_t got = in.read(block.data(), want * stride);
    const std::size_t whole = got / stride;
    for (std::size_t r = 0; r < whole; ++r) {
      const unsigned char* record = reinterpret_cast<const unsigned char*>(block.data()) + r * stride;
      float v[6];
      if (plain) {
        for (int f = 0; f < used; ++f) std::memcpy(&v[f], record + offsets[f], 4);
        bool finite = true;
        for (int f = 0; f < used; ++f) finite = finite && std::isfinite(v[f]);
        if (!finite)
          for (int f = 0; f < used; ++f)
            check_binary_coordinate(in, v[f], f < 3 ? "coordinate" : "normal", done + r);
      } else {
        for (int f = 0; f < used; ++f) {
          const double wide = decode(record + offsets[f], types[f], swap);
          check_binary_coordinate(in, wide, f < 3 ? "coordinate" : "normal", done + r);
          v[f] = static_cast<float>(wide);
        }
      }
      Vec3& p = cloud.points[done + r];
      p[0] = v[0], p[1] = v[1], p[2] = v[2];
      if (layout.normals) {
        Vec3& q = cloud.normals[done + r];
        q[0] = v[3], q[1] = v[4], q[2] = v[5];
      }
    }
    done += whole;
    if (whole < want) truncated_vertices(in, done, n);
  }
}

std::string format_name(Format f) {
  switch (f) {
    case Format::kAscii: return "ASCII PLY";
    case Format::kLittle: return "binary little-endian PLY";
    default: return "binary big-endian PLY";
  }
}

std::string describe(const Header& h, const Element& vertex, const VertexLayout& layout) {
  std::string d = format_name(h.format) + ": " + std::to_string(vertex.count) + " vertices, x y z (";
  const Type tx = vertex.properties[static_cast<std::size_t>(layout.field[0])].type;
  d += name_of(tx);
  d += ")";
  if (layout.normals) {
    d += " with normals nx ny nz (";
    d += name_of(vertex.properties[static_cast<std::size_t>(layout.field[3])].type);
    d += ")";
  }
  std::string ignored;
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    bool used = false;
    for (int f = 0; f < 6; ++f)
      if (layout.field[f] == static_cast<int>(i) && (f < 3 || layout.normals)) used = true;
    if (!used && ignored.size() < 200) ignored += (ignored.empty() ? "" : " ") + vertex.properties[i].name;
    else if (!used && ignored.back() != '.') ignored += " ...";
  }
  if (!ignored.empty()) d += "; vertex properties not used: " + ignored;
  std::string others;
  for (const Element& e : h.elements)
    if (&e != &vertex && others.size() < 200)
      others += (others.empty() ? "" : ", ") + e.name + " (" + std::to_string(e.count) + ")";
    else if (&e != &vertex && others.back() != '.')
      others += ", ...";
  if (!others.empty()) d += "; other elements not read: " + others;
  return d;
}

}  // namespace

void check_binary_coordinate(const Input& in, double value, const char* what,
                             std::uint64_t record) {
  if (!std::isfinite(value))
    in.fail("point " + std::to_string(record + 1) + " has a " + what +
            " that is not a finite number");
  if (std::fabs(value) > static_cast<double>(std::numeric_limits<float>::max()))
    in.fail("point " + std::to_string(record + 1) + " has a " + what +
            " beyond the range of a float (3.4e38)");
}

PointCloud read_ply(Input& in) {
  const Header h = read_header(in);
  const Element* vertex = nullptr;
  for (const Element& e : h.elements)
    if (e.name == "vertex") vertex = &e;
  if (vertex == nullptr) in.fail("the header declares no 'vertex' element");
  const VertexLayout layout = vertex_layout(in, *vertex);
  if (vertex->count > std::numeric_limits<std::uint32_t>::max())
    in.fail("the header declares " + std::to_string(vertex->count) +
            " vertices, more than the 4294967295 a cloud may have");

  const bool binary = h.format != Format::kAscii;
  const bool swap = binary && ((h.format == Format::kLittle) != host_is_little());
  // Before anything is allocated: could the elements up to the vertices fit in the file?
  // A binary record takes at least its scalar bytes, an ASCII one two bytes per property.
  std::uint64_t budget = in.remaining();
  for (const Element& e : h.elements) {
    const std::uint64_t per_record =
        binary ? e.min_binary_bytes() : 2 * static_cast<std::uint64_t>(e.properties.size());
    if (e.count > 0 && per_record == 0)
      in.fail("element '" + e.name + "' has no properties but a count of " +
              std::to_string(e.count));
    // The last ASCII record may lack its "\n": one byte of slack.
    if (!fits(e.count, per_record, budget + (binary ? 0 : 1)))
      in.fail("the header declares " + std::to_string(e.count) + " records of element '" + e.name +
              "', more than the " + std::to_string(in.remaining()) +
              " bytes after it can hold (the count is wrong or the file is truncated)");
    budget -= std::min(budget, e.count * per_record);
    if (&e == vertex) break;
  }

  PointCloud cloud;
  for (const Element& e : h.elements) {
    if (&e == vertex) break;
    if (binary) skip_binary_element(in, e, swap);
    else skip_ascii_element(in, e);
  }
  if (!binary || vertex->has_lists()) {  // (the fixed-size binary path sizes its own)
    cloud.points.reserve(static_cast<std::size_t>(vertex->count));
    if (layout.normals) cloud.normals.reserve(static_cast<std::size_t>(vertex->count));
  }
  if (binary) read_binary_vertices(in, *vertex, layout, swap, cloud);
  else read_ascii_vertices(in, *vertex, layout, cloud);

  // Data after the last element means its count is wrong: points would be lost silently.
  if (&h.elements.back() == vertex) {
    if (binary) {
      const std::uint64_t min_record = std::max<std::uint64_t>(1, vertex->min_binary_bytes());
      if (in.remaining() >= min_record)
        in.fail("it holds " + std::to_string(in.remaining()) + " bytes after the " +
                std::to_string(vertex->count) +
                " vertices its header declares (the vertex count is wrong)");
    } else {
      std::string_view line;
      std::vector<std::string_view> w;
      while (in.next_line(line)) {
        split_words(line, w);
        if (!w.empty())
          in.fail_line("more data after the " + std::to_string(vertex->count) +
                       " vertices the header declares (the vertex count is wrong)");
      }
    }
  }
  cloud.description = describe(h, *vertex, layout);
  return cloud;
}

}  // namespace featurelines::detail
