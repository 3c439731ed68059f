// The one JSON writer of Helmsman: summary.json, optimisation and sweep summaries, reproduce
// reports, the manoeuvre metrics. Every verb writes its JSON through it, so every file has
// the same escaping, the same layout and the same numbers.
//
// Numbers are written by FormatShortest (std::to_chars): the shortest text that reads back
// to the same double, so a file read by Python or C++ gives the exact value that was
// computed. NaN and infinities have no JSON spelling and are written as null.
//
//   JsonWriter j;
//   j.BeginObject();
//   j.Field("scenario", "program05").Field("dt_T", 0.01);
//   j.Key("vessels").BeginArray();
//   j.BeginObject(JsonWriter::kInline).Field("name", "ship").EndObject();
//   j.EndArray();
//   j.EndObject();
//   WriteFileAtomic(path, j.str());
//
// writes
//   {
//     "scenario": "program05",
//     "dt_T": 0.01,
//     "vessels": [
//       {"name": "ship"}
//     ]
//   }
//
// A container opened kInline is written on one line ({"a": 1, "b": 2}), with every
// container inside it. Misuse (a value without a key inside an object, a key outside one,
// an unbalanced End) throws InternalError: it is a programming error, not bad input.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace helmsman {

// The shortest decimal text of v that reads back to v ("0.1", "1e+300", "-3"); "nan", "inf"
// and "-inf" for the non-finite values (JsonWriter writes those as null).
std::string FormatShortest(double v);

// The text of s inside JSON quotes: ", \ and the control characters escaped.
std::string JsonEscape(std::string_view s);

class JsonWriter {
 public:
  enum Layout { kBlock, kInline };

  JsonWriter& BeginObject(Layout layout = kBlock);
  JsonWriter& EndObject();
  JsonWriter& BeginArray(Layout layout = kBlock);
  JsonWriter& EndArray();

  // The key of the next value; only inside an object.
  JsonWriter& Key(std::string_view key);

  JsonWriter& Value(double v);  // shortest round trip; null if not finite
  JsonWriter& Value(int v) { return Integer(v); }
  JsonWriter& Value(long v) { return Integer(v); }
  JsonWriter& Value(long long v) { return Integer(v); }
  JsonWriter& Value(unsigned v) { return Unsigned(v); }
  JsonWriter& Value(unsigned long v) { return Unsigned(v); }
  JsonWriter& Value(unsigned long long v) { return Unsigned(v); }
  JsonWriter& Value(bool v);
  JsonWriter& Value(std::string_view v);
  JsonWriter& Value(const char* v) { return Value(std::string_view(v)); }
  JsonWriter& Value(const std::string& v) { return Value(std::string_view(v)); }
  JsonWriter& Null();
  // Text that is already JSON (a nested document made by another writer), written as it is.
  JsonWriter& Raw(std::string_view json);

  // Key(key) then Value(v).
  template <class T>
  JsonWriter& Field(std::string_view key, const T& v) {
    Key(key);
    return Value(v);
  }
  // An array of numbers or strings, on one line.
  template <class T>
  JsonWriter& Array(const std::vector<T>& values, Layout layout = kInline) {
    BeginArray(layout);
    for (const T& v : values) Value(v);
    return EndArray();
  }

  // The document, ending in a newline; throws InternalError if a container is still open.
  std::string str() const;

 private:
  struct Level {
    bool object;
    bool inline_;
    bool empty = true;
  };
  JsonWriter& Emit(std::string_view text);  // a value's text, after BeforeValue()
  JsonWriter& Integer(long long v);
  JsonWriter& Unsigned(unsigned long long v);
  void Separator();    // the comma, newline and indentation before an element or a key
  void BeforeValue();  // checks, then Separator() unless a key has just been written
  void Open(char bracket, bool object, Layout layout);
  void Close(char bracket, bool object);
  std::string out_;
  std::vector<Level> stack_;
  bool have_key_ = false;
  bool done_ = false;
};

}  // namespace helmsman
