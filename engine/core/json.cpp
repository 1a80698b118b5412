#include "engine/core/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/core/error.h"

namespace semdp {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  Json ParseDocument() {
    Json v = ParseValue();
    SkipSpace();
    if (pos_ != s_.size()) Fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) {
    ThrowBadInput("malformed JSON at offset " + std::to_string(pos_) + ": " + what);
  }
  void SkipSpace() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\n' || s_[pos_] == '\t' || s_[pos_] == '\r'))
      pos_++;
  }
  bool Consume(const char* word) {
    size_t n = std::char_traits<char>::length(word);
    if (s_.compare(pos_, n, word) == 0) {
      pos_ += n;
      return true;
    }
    return false;
  }
  Json ParseValue() {
    SkipSpace();
    if (pos_ >= s_.size()) Fail("unexpected end");
    const char c = s_[pos_];
    if (c == '{') return ParseObject();
    if (c == '[') return ParseArray();
    if (c == '"') return Json(ParseString());
    if (Consume("true")) return Json(true);
    if (Consume("false")) return Json(false);
    if (Consume("null")) return Json();
    return ParseNumber();
  }
  Json ParseNumber() {
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    const double d = std::strtod(begin, &end);
    if (end == begin) Fail("expected a value");
    pos_ += static_cast<size_t>(end - begin);
    return Json(d);
  }
  std::string ParseString() {
    pos_++;  // opening quote
    std::string out;
    while (pos_ < s_.size() && s_[pos_] != '"') {
      char c = s_[pos_++];
      if (c == '\\') {
        if (pos_ >= s_.size()) Fail("unterminated escape");
        const char e = s_[pos_++];
        switch (e) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'r':
            out += '\r';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'u': {
            if (pos_ + 4 > s_.size()) Fail("short \\u escape");
            const unsigned code = std::stoul(s_.substr(pos_, 4), nullptr, 16);
            pos_ += 4;
            if (code < 0x80) {
              out += static_cast<char>(code);
            } else if (code < 0x800) {
              out += static_cast<char>(0xC0 | (code >> 6));
              out += static_cast<char>(0x80 | (code & 0x3F));
            } else {
              out += static_cast<char>(0xE0 | (code >> 12));
              out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
              out += static_cast<char>(0x80 | (code & 0x3F));
            }
            break;
          }
          default:
            out += e;
        }
      } else {
        out += c;
      }
    }
    if (pos_ >= s_.size()) Fail("unterminated string");
    pos_++;
    return out;
  }
  Json ParseArray() {
    pos_++;
    Json a = Json::Array();
    SkipSpace();
    if (pos_ < s_.size() && s_[pos_] == ']') {
      pos_++;
      return a;
    }
    while (true) {
      a.Push(ParseValue());
      SkipSpace();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        pos_++;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == ']') {
        pos_++;
        return a;
      }
      Fail("expected ',' or ']'");
    }
  }
  Json ParseObject() {
    pos_++;
    Json o = Json::Object();
    SkipSpace();
    if (pos_ < s_.size() && s_[pos_] == '}') {
      pos_++;
      return o;
    }
    while (true) {
      SkipSpace();
      if (pos_ >= s_.size() || s_[pos_] != '"') Fail("expected a key");
      std::string key = ParseString();
      SkipSpace();
      if (pos_ >= s_.size() || s_[pos_] != ':') Fail("expected ':'");
      pos_++;
      o.Set(key, ParseValue());
      SkipSpace();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        pos_++;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == '}') {
        pos_++;
        return o;
      }
      Fail("expected ',' or '}'");
    }
  }

  const std::string& s_;
  size_t pos_ = 0;
};

void DumpString(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace

std::string FormatNumber(double d) {
  if (!std::isfinite(d)) return "null";
  if (d == std::floor(d) && std::fabs(d) < 1e15) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.0f", d);
    return buf;
  }
  char buf[32];
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, d);
    if (std::strtod(buf, nullptr) == d) break;
  }
  return buf;
}

Json Json::Parse(const std::string& text) {
  return Parser(text).ParseDocument();
}

bool Json::AsBool() const {
  if (type_ != Type::kBool) ThrowBadInput("JSON value is not a boolean");
  return bool_;
}
double Json::AsNumber() const {
  if (type_ != Type::kNumber) ThrowBadInput("JSON value is not a number");
  return number_;
}
const std::string& Json::AsString() const {
  if (type_ != Type::kString) ThrowBadInput("JSON value is not a string");
  return string_;
}
const std::vector<Json>& Json::AsArray() const {
  if (type_ != Type::kArray) ThrowBadInput("JSON value is not an array");
  return array_;
}
size_t Json::size() const {
  if (type_ == Type::kArray) return array_.size();
  if (type_ == Type::kObject) return object_.size();
  return 0;
}

Json& Json::Set(const std::string& key, Json value) {
  if (type_ == Type::kNull) type_ = Type::kObject;
  if (type_ != Type::kObject) ThrowBadInput("JSON value is not an object");
  for (auto& kv : object_) {
    if (kv.first == key) {
      kv.second = std::move(value);
      return *this;
    }
  }
  object_.emplace_back(key, std::move(value));
  return *this;
}
const Json& Json::Get(const std::string& key) const {
  if (type_ != Type::kObject) ThrowBadInput("JSON value is not an object");
  for (const auto& kv : object_)
    if (kv.first == key) return kv.second;
  ThrowBadInput("JSON object has no key '" + key + "'");
}
bool Json::Has(const std::string& key) const {
  if (type_ != Type::kObject) return false;
  for (const auto& kv : object_)
    if (kv.first == key) return true;
  return false;
}
Json& Json::Push(Json value) {
  if (type_ == Type::kNull) type_ = Type::kArray;
  if (type_ != Type::kArray) ThrowBadInput("JSON value is not an array");
  array_.push_back(std::move(value));
  return *this;
}
const Json& Json::operator[](size_t i) const {
  if (type_ != Type::kArray || i >= array_.size()) ThrowBadInput("JSON index out of range");
  return array_[i];
}

std::string Json::Dump(int indent) const {
  std::string out;
  DumpTo(out, indent, 0);
  return out;
}

void Json::DumpTo(std::string& out, int indent, int depth) const {
  auto newline = [&](int d) {
    if (indent > 0) {
      out += '\n';
      out.append(static_cast<size_t>(indent * d), ' ');
    }
  };
  switch (type_) {
    case Type::kNull:
      out += "null";
      break;
    case Type::kBool:
      out += bool_ ? "true" : "false";
      break;
    case Type::kNumber:
      out += FormatNumber(number_);
      break;
    case Type::kString:
      DumpString(out, string_);
      break;
    case Type::kArray: {
      out += '[';
      // Arrays of plain numbers stay on one line even when pretty-printing.
      bool flat = true;
      for (const Json& v : array_)
        flat = flat && (v.type_ != Type::kArray && v.type_ != Type::kObject);
      for (size_t i = 0; i < array_.size(); ++i) {
        if (i) out += indent > 0 && flat ? ", " : ",";
        if (!flat) newline(depth + 1);
        array_[i].DumpTo(out, indent, depth + 1);
      }
      if (!flat && !array_.empty()) newline(depth);
      out += ']';
      break;
    }
    case Type::kObject: {
      out += '{';
      for (size_t i = 0; i < object_.size(); ++i) {
        if (i) out += ',';
        newline(depth + 1);
        DumpString(out, object_[i].first);
        out += indent > 0 ? ": " : ":";
        object_[i].second.DumpTo(out, indent, depth + 1);
      }
      if (!object_.empty()) newline(depth);
      out += '}';
      break;
    }
  }
}

}  // namespace semdp
