#include "sph/io/input_record.hpp"

#include "sph/io/error.hpp"
#include "sph/io/install_layout.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>

namespace intusph {

void check_input_file(const std::string& file, const std::string& what,
                      unsigned long long max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec || !fs::exists(status)) return; // the reader says it cannot open it, in its words
  if (fs::is_directory(status))
    throw InputError(echoed(file) + ": a folder, not a file; expected " + what);
  if (!fs::is_regular_file(status))
    throw InputError(echoed(file) +
                     ": not a regular file (a device, a pipe or a socket, which could be read "
                     "forever); expected " +
                     what);
  const auto size = fs::file_size(file, ec);
  if (!ec && size > max_bytes) {
    const bool mib = max_bytes < (1ull << 30);
    const auto unit = mib ? (1ull << 20) : (1ull << 30);
    throw InputError(echoed(file) + ": " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(max_bytes / unit) + (mib ? " MiB" : " GiB") + " that " + what +
                     " may hold");
  }
}

namespace {
std::mutex& record_lock() {
  static std::mutex lock;
  return lock;
}
std::vector<RecordedInput>& record() {
  static std::vector<RecordedInput> files;
  return files;
}
} // namespace

std::string sha256_of_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(),
                                                                        &EVP_MD_CTX_free);
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha256(), nullptr) != 1) return {};
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    if (in.gcount() > 0 && EVP_DigestUpdate(context.get(), buffer, in.gcount()) != 1) return {};
  }
  if (in.bad()) return {};
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context.get(), digest, &length) != 1) return {};
  std::string hex;
  char pair[3];
  for (unsigned int k = 0; k < length; ++k) {
    std::snprintf(pair, sizeof pair, "%02x", digest[k]);
    hex += pair;
  }
  return hex;
}

void record_input_file(const std::string& path) {
  {
    std::lock_guard<std::mutex> hold(record_lock());
    for (const auto& file : record())
      if (file.path == path) return;
  }
  // Hashed outside the lock: the readers of a multi-threaded study need not queue on it.
  std::string hash = sha256_of_file(path);
  if (hash.empty()) hash = "unreadable";
  std::lock_guard<std::mutex> hold(record_lock());
  for (const auto& file : record())
    if (file.path == path) return;
  record().push_back({path, std::move(hash)});
}

std::vector<RecordedInput> recorded_inputs() {
  std::lock_guard<std::mutex> hold(record_lock());
  return record();
}

std::string provenance_line(const std::string& command_line) {
  // One line whatever the arguments hold: a control character (a newline in a quoted
  // argument) would end the comment and start a data row.
  std::string command = command_line;
  for (char& c : command)
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
  std::string line = "# provenance: intusph " + std::string(intusph_version()) + " (commit " +
                     intusph_commit() + "); command: " + command + "; inputs:";
  const auto inputs = recorded_inputs();
  if (inputs.empty()) line += " none";
  for (std::size_t k = 0; k < inputs.size(); ++k)
    line += (k == 0 ? " " : ", ") + inputs[k].path + " sha256 " + inputs[k].sha256;
  return line + "\n";
}

} // namespace intusph
