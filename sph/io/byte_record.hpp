// A state written as raw bytes into a string, for a part of the checkpoint that a module owns
// (the bubble gas's census, sph/physics/bubble_gas.hpp): values and arrays exactly as they are
// in memory, so a restart reads back the same bits. The checkpoint's CRC covers the string; the
// reader here only guards against reading past its end, and the module checks what it reads.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace intusph {

class ByteRecordWriter {
public:
  template <class T> void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    text_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  template <class T> void put_vector(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(static_cast<std::uint64_t>(values.size()));
    if (!values.empty())
      text_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  const std::string& text() const { return text_; }

private:
  std::string text_;
};

// Every read returns false, and leaves its target alone, when the record holds too few bytes.
class ByteRecordReader {
public:
  explicit ByteRecordReader(const std::string& text) : text_(text) {}
  template <class T> bool get(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (text_.size() - at_ < sizeof value) return false;
    std::memcpy(&value, text_.data() + at_, sizeof value);
    at_ += sizeof value;
    return true;
  }
  template <class T> bool get_vector(std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::uint64_t n = 0;
    if (!get(n) || n > (text_.size() - at_) / sizeof(T)) return false;
    values.resize(static_cast<std::size_t>(n));
    if (n > 0) std::memcpy(values.data(), text_.data() + at_, values.size() * sizeof(T));
    at_ += values.size() * sizeof(T);
    return true;
  }
  bool used_up() const { return at_ == text_.size(); }

private:
  const std::string& text_;
  std::size_t at_ = 0;
};

} // namespace intusph
