// A small JSON value: the program's --json output, JSONL sidecars, settings and checkpoint
// headers. Parsing is nlohmann::json's strict reader (Debian's nlohmann-json3-dev) with a
// nesting limit; integers stay exact in 64 bits, other numbers are doubles; object keys keep
// insertion order so that output is stable and readable.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace semdp {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  Json() = default;
  Json(std::nullptr_t) {}
  Json(bool b) : type_(Type::kBool), bool_(b) {}
  Json(double d) : type_(Type::kNumber), number_(d) {}
  Json(int i) : Json(static_cast<long long>(i)) {}
  Json(long i) : Json(static_cast<long long>(i)) {}
  Json(long long i)
      : type_(Type::kNumber),
        number_(static_cast<double>(i)),
        integer_(Integer::kSigned),
        int_(i) {}
  Json(unsigned long i) : Json(static_cast<unsigned long long>(i)) {}
  Json(unsigned long long i)
      : type_(Type::kNumber),
        number_(static_cast<double>(i)),
        integer_(Integer::kUnsigned),
        uint_(i) {}
  Json(const char* s) : type_(Type::kString), string_(s) {}
  Json(std::string s) : type_(Type::kString), string_(std::move(s)) {}
  template <typename T>
  Json(const std::vector<T>& values) : type_(Type::kArray) {
    for (const T& v : values) array_.emplace_back(v);
  }

  static Json Array() {
    Json j;
    j.type_ = Type::kArray;
    return j;
  }
  static Json Object() {
    Json j;
    j.type_ = Type::kObject;
    return j;
  }
  // Strict JSON (no NaN, Infinity, hex, leading zeros or plus signs; valid UTF-8 and escapes),
  // nested at most kMaxDepth deep, numbers finite. Throws semdp::Error (bad input) with where
  // and what went wrong.
  static constexpr int kMaxDepth = 64;
  static Json Parse(const std::string& text);

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  bool is_number() const { return type_ == Type::kNumber; }
  bool is_string() const { return type_ == Type::kString; }
  bool is_array() const { return type_ == Type::kArray; }
  bool is_object() const { return type_ == Type::kObject; }

  // Accessors throw semdp::Error when the type does not match.
  bool AsBool() const;
  double AsNumber() const;
  // Integers, exact in 64 bits: a number written as an integer in range, or a double that is
  // integral and at most 2^53 in size. Throw semdp::Error (bad input) otherwise.
  long long AsInt64() const;
  unsigned long long AsUint64() const;
  const std::string& AsString() const;
  const std::vector<Json>& AsArray() const;
  size_t size() const;

  // Object access. Set appends or replaces; Get throws if absent; Has tests.
  Json& Set(const std::string& key, Json value);
  const Json& Get(const std::string& key) const;
  bool Has(const std::string& key) const;
  const std::vector<std::pair<std::string, Json>>& Items() const { return object_; }

  // Array access.
  Json& Push(Json value);
  const Json& operator[](size_t i) const;

  // Compact by default; indent > 0 pretty-prints. Non-finite numbers are written as null.
  std::string Dump(int indent = 0) const;

 private:
  void DumpTo(std::string& out, int indent, int depth) const;

  enum class Integer : unsigned char { kNone, kSigned, kUnsigned };

  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0.0;  // always set for numbers; exact below when integer_ says so
  Integer integer_ = Integer::kNone;
  long long int_ = 0;
  unsigned long long uint_ = 0;
  std::string string_;
  std::vector<Json> array_;
  std::vector<std::pair<std::string, Json>> object_;
};

// Formats a double with up to 17 significant digits, shortest exact form first.
std::string FormatNumber(double d);

}  // namespace semdp
