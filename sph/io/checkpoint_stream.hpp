// The byte streams of intusph-sph's checkpoint (RUNDIR/checkpoint/state.bin): everything
// written goes through a running CRC-32 (zlib) that is stored as the file's last four
// bytes, and every read is bounds-checked against the file, so a truncated or corrupted
// checkpoint is refused with one line naming the file, never read into memory unchecked.
#pragma once

#include "sph/io/error.hpp"

#include <zlib.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace intusph {

class CheckpointWriter {
public:
  explicit CheckpointWriter(const std::filesystem::path& file)
      : file_(file), out_(file, std::ios::binary) {}
  void bytes(const void* data, std::size_t size) {
    if (size == 0) return; // (an empty array's data() may be null, which zlib reads as "reset")
    out_.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    crc_ = ::crc32_z(crc_, static_cast<const Bytef*>(data), size);
  }
  template <class T> void put(const T& value) { bytes(&value, sizeof value); }
  void put_string(const std::string& text) {
    put(static_cast<std::uint32_t>(text.size()));
    bytes(text.data(), text.size());
  }
  // Writes the CRC trailer and flushes; false if anything failed to reach the file.
  bool finish() {
    const auto crc = static_cast<std::uint32_t>(crc_);
    out_.write(reinterpret_cast<const char*>(&crc), sizeof crc);
    out_.flush();
    return static_cast<bool>(out_);
  }

private:
  std::filesystem::path file_;
  std::ofstream out_;
  uLong crc_ = ::crc32_z(0L, Z_NULL, 0);
};

class CheckpointReader {
public:
  explicit CheckpointReader(const std::filesystem::path& file) : file_(file) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    in_.open(file, std::ios::binary);
    if (ec || !in_) throw InputError(file.string() + ": no checkpoint to restart from");
    if (size < sizeof(std::uint32_t)) fail("is empty or truncated");
    remaining_ = size - sizeof(std::uint32_t); // the CRC trailer is not payload
  }
  std::uint64_t remaining() const { return remaining_; }
  void bytes(void* data, std::size_t size) {
    if (size == 0) return;
    if (size > remaining_) fail("is truncated or corrupt (a field runs past its end)");
    in_.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
    if (!in_) fail("could not be read");
    crc_ = ::crc32_z(crc_, static_cast<const Bytef*>(data), size);
    remaining_ -= size;
  }
  template <class T> void get(T& value) { bytes(&value, sizeof value); }
  std::string get_string(std::size_t longest) {
    std::uint32_t length = 0;
    get(length);
    if (length > longest || length > remaining_) fail("is corrupt (a text field's length)");
    std::string text(length, ' ');
    bytes(text.data(), length);
    return text;
  }
  // Checks that the payload is used up and matches the stored CRC-32.
  void finish() {
    if (remaining_ != 0) fail("is corrupt (bytes left over after the particle arrays)");
    std::uint32_t stored = 0;
    in_.read(reinterpret_cast<char*>(&stored), sizeof stored);
    if (!in_ || stored != static_cast<std::uint32_t>(crc_))
      fail("is corrupt (its CRC-32 does not match its contents)");
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_.string() + ": checkpoint " + what);
  }

private:
  std::filesystem::path file_;
  std::ifstream in_;
  std::uint64_t remaining_ = 0;
  uLong crc_ = ::crc32_z(0L, Z_NULL, 0);
};

} // namespace intusph
