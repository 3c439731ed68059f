#include "helmsman/json.hpp"

#include <charconv>
#include <cmath>

#include "helmsman/errors.hpp"

namespace helmsman {

std::string FormatShortest(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}

std::string JsonEscape(std::string_view s) {
  static const char kHex[] = "0123456789abcdef";
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\t':
        o += "\\t";
        break;
      case '\r':
        o += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          o += "\\u00";
          o += kHex[(c >> 4) & 0xf];
          o += kHex[c & 0xf];
        } else {
          o += c;
        }
    }
  }
  return o;
}

void JsonWriter::Separator() {
  Level& l = stack_.back();
  if (!l.empty) out_ += l.inline_ ? ", " : ",";
  if (!l.inline_) {
    out_ += '\n';
    out_.append(2 * stack_.size(), ' ');
  }
  l.empty = false;
}

void JsonWriter::BeforeValue() {
  if (done_) throw InternalError("JsonWriter: a value after the end of the document");
  if (stack_.empty()) return;  // the top-level value
  if (have_key_) {             // Key() wrote the separator and the indentation
    have_key_ = false;
    return;
  }
  if (stack_.back().object) throw InternalError("JsonWriter: a value inside an object without a key");
  Separator();
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  if (stack_.empty() || !stack_.back().object)
    throw InternalError("JsonWriter: key '" + std::string(key) + "' outside an object");
  if (have_key_) throw InternalError("JsonWriter: key '" + std::string(key) + "' after a key");
  Separator();
  out_ += '"';
  out_ += JsonEscape(key);
  out_ += "\": ";
  have_key_ = true;
  return *this;
}

void JsonWriter::Open(char bracket, bool object, Layout layout) {
  BeforeValue();
  out_ += bracket;
  const bool in_inline = !stack_.empty() && stack_.back().inline_;
  stack_.push_back(Level{object, layout == kInline || in_inline});
}

void JsonWriter::Close(char bracket, bool object) {
  if (stack_.empty() || stack_.back().object != object || have_key_)
    throw InternalError(std::string("JsonWriter: unbalanced '") + bracket + "'");
  const Level l = stack_.back();
  stack_.pop_back();
  if (!l.inline_ && !l.empty) {
    out_ += '\n';
    out_.append(2 * stack_.size(), ' ');
  }
  out_ += bracket;
  if (stack_.empty()) done_ = true;
}

JsonWriter& JsonWriter::BeginObject(Layout layout) {
  Open('{', true, layout);
  return *this;
}
JsonWriter& JsonWriter::EndObject() {
  Close('}', true);
  return *this;
}
JsonWriter& JsonWriter::BeginArray(Layout layout) {
  Open('[', false, layout);
  return *this;
}
JsonWriter& JsonWriter::EndArray() {
  Close(']', false);
  return *this;
}

JsonWriter& JsonWriter::Emit(std::string_view text) {
  BeforeValue();
  out_ += text;
  if (stack_.empty()) done_ = true;  // a top-level scalar is the whole document
  return *this;
}

JsonWriter& JsonWriter::Value(double v) { return Emit(std::isfinite(v) ? FormatShortest(v) : "null"); }
JsonWriter& JsonWriter::Integer(long long v) { return Emit(std::to_string(v)); }
JsonWriter& JsonWriter::Unsigned(unsigned long long v) { return Emit(std::to_string(v)); }
JsonWriter& JsonWriter::Value(bool v) { return Emit(v ? "true" : "false"); }
JsonWriter& JsonWriter::Value(std::string_view v) { return Emit("\"" + JsonEscape(v) + "\""); }
JsonWriter& JsonWriter::Null() { return Emit("null"); }
JsonWriter& JsonWriter::Raw(std::string_view json) { return Emit(json); }

std::string JsonWriter::str() const {
  if (!stack_.empty() || have_key_ || !done_) throw InternalError("JsonWriter: the document is not complete");
  return out_ + "\n";
}

}  // namespace helmsman
