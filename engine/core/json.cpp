#include "engine/core/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "engine/core/error.h"

namespace semdp {
namespace {

using Nl = nlohmann::ordered_json;

Json FromNlohmann(const Nl& v) {
  switch (v.type()) {
    case Nl::value_t::null:
      return Json();
    case Nl::value_t::boolean:
      return Json(v.get<bool>());
    case Nl::value_t::number_integer:
      return Json(v.get<long long>());
    case Nl::value_t::number_unsigned:
      return Json(v.get<unsigned long long>());
    case Nl::value_t::number_float: {
      const double d = v.get<double>();
      if (!std::isfinite(d)) ThrowBadInput("malformed JSON: a number is out of range");
      return Json(d);
    }
    case Nl::value_t::string:
      return Json(v.get<std::string>());
    case Nl::value_t::array: {
      Json a = Json::Array();
      for (const Nl& e : v) a.Push(FromNlohmann(e));
      return a;
    }
    case Nl::value_t::object: {
      Json o = Json::Object();
      for (const auto& [key, e] : v.items()) o.Set(key, FromNlohmann(e));
      return o;
    }
    default:
      ThrowBadInput("malformed JSON: binary values are not JSON");
  }
}

// nlohmann's messages look like "[json.exception.parse_error.101] parse error at line 1,
// column 3: syntax error while parsing value - invalid literal; last read: 'nan'": keep what
// follows the tag, and keep it short.
std::string ShortReason(const std::string& what) {
  std::string s = what;
  const size_t tag = s.find("] ");
  if (tag != std::string::npos) s = s.substr(tag + 2);
  if (s.size() > 200) s = s.substr(0, 200) + "...";
  return s;
}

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
  // The callback sees every nesting level as it opens; refusing one past the limit keeps both
  // the parser and the conversion below shallow.
  const Nl::parser_callback_t limit = [](int depth, Nl::parse_event_t event, Nl&) {
    if ((event == Nl::parse_event_t::object_start || event == Nl::parse_event_t::array_start) &&
        depth >= kMaxDepth)
      ThrowBadInput("malformed JSON: nested more than " + std::to_string(kMaxDepth) +
                    " levels deep");
    return true;
  };
  Nl v;
  try {
    v = Nl::parse(text, limit, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const nlohmann::json::exception& e) {
    ThrowBadInput("malformed JSON: " + ShortReason(e.what()));
  }
  return FromNlohmann(v);
}

bool Json::AsBool() const {
  if (type_ != Type::kBool) ThrowBadInput("JSON value is not a boolean");
  return bool_;
}
double Json::AsNumber() const {
  if (type_ != Type::kNumber) ThrowBadInput("JSON value is not a number");
  return number_;
}
long long Json::AsInt64() const {
  if (type_ != Type::kNumber) ThrowBadInput("JSON value is not a number");
  if (integer_ == Integer::kSigned) return int_;
  if (integer_ == Integer::kUnsigned && uint_ <= 9223372036854775807ULL)
    return static_cast<long long>(uint_);
  if (integer_ == Integer::kNone && number_ == std::floor(number_) &&
      std::fabs(number_) <= 9007199254740992.0)
    return static_cast<long long>(number_);
  ThrowBadInput("JSON number " + FormatNumber(number_) + " is not a 64-bit integer");
}
unsigned long long Json::AsUint64() const {
  if (type_ != Type::kNumber) ThrowBadInput("JSON value is not a number");
  if (integer_ == Integer::kUnsigned) return uint_;
  if (integer_ == Integer::kSigned && int_ >= 0) return static_cast<unsigned long long>(int_);
  if (integer_ == Integer::kNone && number_ == std::floor(number_) && number_ >= 0 &&
      number_ <= 9007199254740992.0)
    return static_cast<unsigned long long>(number_);
  ThrowBadInput("JSON number " + FormatNumber(number_) + " is not an unsigned 64-bit integer");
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
      if (integer_ == Integer::kSigned)
        out += std::to_string(int_);
      else if (integer_ == Integer::kUnsigned)
        out += std::to_string(uint_);
      else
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
