#include "ply_check.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "voxplan/io/format_error.hpp"

namespace voxplan::io::detail {

namespace {

// The scalar types of PLY, as CGAL 5.5's reader maps their names.
enum class Scalar { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::optional<Scalar> scalar_named(const std::string& name) {
  if (name == "char" || name == "int8") return Scalar::int8;
  if (name == "uchar" || name == "uint8") return Scalar::uint8;
  if (name == "short" || name == "int16") return Scalar::int16;
  if (name == "ushort" || name == "uint16") return Scalar::uint16;
  if (name == "int" || name == "int32") return Scalar::int32;
  if (name == "uint" || name == "uint32") return Scalar::uint32;
  if (name == "float" || name == "float32") return Scalar::float32;
  if (name == "double" || name == "float64") return Scalar::float64;
  return std::nullopt;
}

std::size_t size_of(Scalar s) {
  switch (s) {
    case Scalar::int8:
    case Scalar::uint8:
      return 1;
    case Scalar::int16:
    case Scalar::uint16:
      return 2;
    case Scalar::int32:
    case Scalar::uint32:
    case Scalar::float32:
      return 4;
    case Scalar::float64:
      return 8;
  }
  return 8;
}

bool is_float(Scalar s) { return s == Scalar::float32 || s == Scalar::float64; }
bool is_signed(Scalar s) {
  return s == Scalar::int8 || s == Scalar::int16 || s == Scalar::int32 || is_float(s);
}

struct Property {
  std::string name;
  std::string type_name;          // as the header writes it ("list" for a list)
  Scalar type = Scalar::float32;  // a list's item type
  bool list = false;
  Scalar count_type = Scalar::uint8;
};

struct Element {
  std::string name;
  unsigned long long count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, binary_little_endian, binary_big_endian };

// The body, value by value, as CGAL 5.5's reader takes it from the stream.
class BodyReader {
 public:
  BodyReader(std::string_view body, Format format) : body_(body), format_(format) {}

  std::size_t remaining() const { return body_.size() - at_; }

  /// Skips one scalar; false if CGAL's read of it fails (the file ends, or in ASCII a token that
  /// is no number of the type).
  bool skip(Scalar type) {
    if (format_ != Format::ascii) return advance(size_of(type));
    return is_float(type) ? ascii_float(type) : ascii_integer(type).has_value();
  }

  /// A list's count as CGAL's reader takes it (it sizes a std::vector by it before reading the
  /// items); nullopt if the read fails. Negative for a negative count of a signed type.
  std::optional<long long> count(Scalar type) {
    if (format_ != Format::ascii) return binary_integer(type);
    return ascii_integer(type);
  }

 private:
  bool advance(std::size_t bytes) {
    if (bytes > remaining()) return false;
    at_ += bytes;
    return true;
  }

  std::optional<long long> binary_integer(Scalar type) {
    const std::size_t n = size_of(type);
    if (n > remaining()) return std::nullopt;
    unsigned long long bits = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const auto byte = static_cast<unsigned char>(body_[at_ + i]);
      const std::size_t shift = format_ == Format::binary_little_endian ? i : n - 1 - i;
      bits |= static_cast<unsigned long long>(byte) << (8 * shift);
    }
    at_ += n;
    if (is_signed(type) && (bits >> (8 * n - 1)) != 0)
      return static_cast<long long>(bits) - (1LL << (8 * n));  // two's complement (n <= 4)
    return static_cast<long long>(bits);
  }

  bool skip_whitespace() {
    while (at_ < body_.size() && std::isspace(static_cast<unsigned char>(body_[at_]))) ++at_;
    return at_ < body_.size();
  }

  // `stream >> t` for an integer type (libstdc++: an optional sign, then decimal digits, at least
  // one; a value the type cannot hold fails, an unsigned type takes a negative value modulo 2^n);
  // char types are read through short and unsigned short and then narrowed, as CGAL does.
  std::optional<long long> ascii_integer(Scalar type) {
    if (!skip_whitespace()) return std::nullopt;
    bool negative = false;
    if (body_[at_] == '+' || body_[at_] == '-') negative = body_[at_++] == '-';
    const std::size_t digits_from = at_;
    unsigned long long magnitude = 0;
    bool overflow = false;
    for (; at_ < body_.size() && std::isdigit(static_cast<unsigned char>(body_[at_])); ++at_) {
      const auto digit = static_cast<unsigned long long>(body_[at_] - '0');
      if (magnitude > (std::numeric_limits<unsigned long long>::max() - digit) / 10)
        overflow = true;
      else
        magnitude = magnitude * 10 + digit;
    }
    if (at_ == digits_from || overflow) return std::nullopt;
    const Scalar read_as = type == Scalar::int8    ? Scalar::int16
                           : type == Scalar::uint8 ? Scalar::uint16
                                                   : type;
    const unsigned bits = static_cast<unsigned>(8 * size_of(read_as));
    long long value = 0;
    if (is_signed(read_as)) {
      const unsigned long long limit = (1ULL << (bits - 1)) - (negative ? 0 : 1);
      if (magnitude > limit) return std::nullopt;
      value = negative ? -static_cast<long long>(magnitude) : static_cast<long long>(magnitude);
    } else {
      const unsigned long long modulus = 1ULL << bits;
      if (magnitude >= modulus) return std::nullopt;
      value = static_cast<long long>(negative ? (modulus - magnitude) % modulus : magnitude);
    }
    if (type == Scalar::int8) return static_cast<std::int8_t>(value);
    if (type == Scalar::uint8) return static_cast<std::uint8_t>(value);
    return value;
  }

  // `stream >> t` for float and double, which CGAL's `iformat` is outside MSVC (libstdc++'s
  // num_get: an optional sign, digits with at most one '.', then at most one 'e' or 'E' after a
  // digit, with an optional sign; the whole run must be a number strtod reads, and a value out of
  // the type's range fails). "1e" fails, though sscanf would read it as 1.
  bool ascii_float(Scalar type) {
    if (!skip_whitespace()) return false;
    std::string run;
    if (body_[at_] == '+' || body_[at_] == '-') run += body_[at_++];
    bool mantissa = false, point = false, exponent = false;
    while (at_ < body_.size()) {
      const char c = body_[at_];
      if (std::isdigit(static_cast<unsigned char>(c))) {
        mantissa = true;
      } else if (c == '.' && !point && !exponent) {
        point = true;
      } else if ((c == 'e' || c == 'E') && !exponent && mantissa) {
        exponent = true;
        run += 'e';
        ++at_;
        if (at_ < body_.size() && (body_[at_] == '+' || body_[at_] == '-')) run += body_[at_++];
        continue;
      } else {
        break;
      }
      run += c;
      ++at_;
    }
    char* end = nullptr;
    const double value =
        type == Scalar::float32 ? std::strtof(run.c_str(), &end) : std::strtod(run.c_str(), &end);
    return end != run.c_str() && *end == '\0' && !std::isinf(value);
  }

  std::string_view body_;
  Format format_;
  std::size_t at_ = 0;
};

/// A name from the file as an error message shows it: at most 40 characters, each byte that is
/// not printable ASCII as '?'.
std::string printable(const std::string& name) {
  std::string shown = name.substr(0, 40);
  for (char& c : shown)
    if (!std::isprint(static_cast<unsigned char>(c))) c = '?';
  return name.size() > 40 ? shown + "..." : shown;
}

std::string item_of(const Element& element, unsigned long long item, const Property& property) {
  return "PLY element " + printable(element.name) + ", item " + std::to_string(item) +
         ", property " + printable(property.name);
}

}  // namespace

void check_ply_file(const std::string& path) {
  const std::string content = read_text_file(path);
  const auto refuse = [&](const std::string& problem) { throw FormatError(path, problem); };

  // The header, line by line as CGAL 5.5's PLY_reader::init reads it: "ply" on line 1, the format
  // on line 2 (whatever its first word), then keywords; a line it cannot parse makes it refuse
  // the file, and so does this check (returning lets CGAL say so).
  std::vector<Element> elements;
  Format format = Format::ascii;
  std::size_t at = 0, line_number = 0;
  bool ended = false;
  while (at < content.size()) {
    std::size_t end = content.find('\n', at);
    if (end == std::string::npos) end = content.size();
    std::istringstream words(content.substr(at, end - at));
    at = std::min(end + 1, content.size());
    ++line_number;
    if (line_number == 1) {
      std::string signature;
      if (!(words >> signature) || signature != "ply") return;
      continue;
    }
    if (line_number == 2) {
      std::string tag, name, version;
      if (!(words >> tag >> name >> version)) return;
      if (name == "ascii")
        format = Format::ascii;
      else if (name == "binary_little_endian")
        format = Format::binary_little_endian;
      else if (name == "binary_big_endian")
        format = Format::binary_big_endian;
      else
        return;
      continue;
    }
    std::string keyword;
    if (!(words >> keyword)) return;
    if (keyword == "element") {
      Element element;
      if (!(words >> element.name >> element.count)) return;
      elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (elements.empty()) refuse("a PLY property comes before any element");
      std::string type, name;
      if (!(words >> type >> name)) return;
      Property property;
      property.type_name = type;
      if (type == "list") {
        std::string item_type;
        if (!(words >> item_type >> property.name)) return;
        const auto count_type = scalar_named(name), items = scalar_named(item_type);
        if (!count_type || !items)
          refuse("unknown PLY list type \"" + printable(count_type ? item_type : name) + "\"");
        // CGAL 5.5 ignores a list counted by a float (and then reads the body out of step).
        if (is_float(*count_type)) refuse("a PLY list counted by " + name + ", not an integer");
        property.list = true;
        property.count_type = *count_type;
        property.type = *items;
      } else {
        const auto scalar = scalar_named(type);
        if (!scalar) refuse("unknown PLY property type \"" + printable(type) + "\"");
        property.name = name;
        property.type = *scalar;
      }
      elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      ended = true;
      break;
    }
  }
  // CGAL 5.5 reads on past a header that never ends, and "skips" an element of no properties
  // count times without reading (an endless loop under the sanitizers for a count of 5.8·10^15,
  // found by fuzz/mesh_ply).
  if (!ended) refuse("the PLY header has no end_header line (truncated or garbled file?)");

  const std::size_t size = content.size();
  for (const Element& element : elements) {
    std::size_t bytes = 0;  // the least an item takes in the file
    for (const Property& p : element.properties)
      bytes += format == Format::ascii ? 2 : size_of(p.list ? p.count_type : p.type);
    if (element.count > size / std::max<std::size_t>(bytes, 2))
      refuse("the header promises " + std::to_string(element.count) + " " +
             printable(element.name) + " elements, more than its " + std::to_string(size) +
             " bytes can hold");
    const bool vertex = element.name == "vertex" || element.name == "vertices";
    const bool face = element.name == "face" || element.name == "faces";
    // The first property of a name: the one CGAL's reader tests and reads.
    const auto first = [&](const std::string& name) -> const Property* {
      for (const Property& p : element.properties)
        if (p.name == name) return &p;
      return nullptr;
    };
    // CGAL reads a vertex's coordinates as float or double, and a halfedge's source and target
    // as unsigned int, from the first property of the name, without checking its type (a
    // null-pointer access otherwise).
    for (const Property& p : element.properties) {
      const bool coordinate = p.name == "x" || p.name == "y" || p.name == "z";
      if (vertex && coordinate && (p.list || !is_float(p.type)))
        refuse("PLY vertex coordinate " + p.name + " is " + printable(p.type_name) +
               ", not float or double");
      if (element.name == "halfedge" && (p.name == "source" || p.name == "target") &&
          (p.list || p.type != Scalar::uint32))
        refuse("PLY halfedge " + p.name + " is " + printable(p.type_name) + ", not uint");
    }
    // Colours: where CGAL's test finds r, g and b as uchar (the first property of each name), it
    // reads red, green and blue if red is uchar, else r, g and b, without checking their types.
    const auto is_uchar = [&](const std::string& name) {
      const Property* p = first(name);
      return p && !p->list && p->type == Scalar::uint8;
    };
    if ((vertex || face) && (is_uchar("red") || is_uchar("r")) &&
        (is_uchar("green") || is_uchar("g")) && (is_uchar("blue") || is_uchar("b"))) {
      const bool long_names = is_uchar("red");
      for (const std::string name :
           {long_names ? "red" : "r", long_names ? "green" : "g", long_names ? "blue" : "b"})
        if (first(name) && !is_uchar(name))
          refuse("PLY colour " + name + " is " + printable(first(name)->type_name) +
                 ", not uchar, beside uchar colours");
    }
    if (vertex)
      for (const char* axis : {"x", "y", "z"})
        if (!first(axis))
          refuse(std::string("the PLY vertex element has no ") + axis +
                 " property (CGAL's reader needs x, y and z)");
  }

  // The body, value by value. CGAL's reader sizes a list by the count it reads before it reads the
  // items, and once a read has failed it goes on "reading" counts from the failed stream, which
  // leave its variables uninitialised: a file whose body does not read in full is refused here
  // (CGAL would refuse it at the end too), and so is a count the rest of the file cannot hold.
  BodyReader body(std::string_view(content).substr(at), format);
  for (const Element& element : elements) {
    for (unsigned long long item = 0; item < element.count; ++item) {
      for (const Property& p : element.properties) {
        if (!p.list) {
          if (!body.skip(p.type))
            refuse(item_of(element, item, p) + " cannot be read (truncated or garbled file?)");
          continue;
        }
        const std::optional<long long> count = body.count(p.count_type);
        if (!count)
          refuse(item_of(element, item, p) +
                 ": the list's count cannot be read (truncated or garbled file?)");
        if (*count < 0)
          refuse(item_of(element, item, p) + ": a negative list count, " + std::to_string(*count) +
                 " (garbled file?)");
        const std::size_t least = format == Format::ascii ? 2 : size_of(p.type);
        if (static_cast<unsigned long long>(*count) > body.remaining() / least)
          refuse(item_of(element, item, p) + ": a list of " + std::to_string(*count) +
                 " items, more than the file holds (garbled file?)");
        for (long long k = 0; k < *count; ++k)
          if (!body.skip(p.type))
            refuse(item_of(element, item, p) + " cannot be read (truncated or garbled file?)");
      }
    }
  }
}

}  // namespace voxplan::io::detail
