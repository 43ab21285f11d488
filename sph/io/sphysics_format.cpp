#include "sph/io/sphysics_format.hpp"

#include "sph/io/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace intusph::sphysics {

std::string list_int(long long value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%12lld", value);
  return buffer;
}

std::string list_real4(float value) {
  // gfortran prints REAL*4 list-directed as 1PG with 9 significant digits: fixed notation
  // when the rounded value lies in [0.1, 1e9), followed by four blanks where the exponent
  // would stand; scientific E notation otherwise. One leading blank separates records.
  char field[64];
  if (!std::isfinite(value)) { // a blown-up particle's field; gfortran writes the word
    std::snprintf(field, sizeof field, "%s",
                  std::isnan(value) ? "NaN"
                  : value > 0       ? "Infinity"
                                    : "-Infinity");
  } else if (value == 0.0f) {
    std::snprintf(field, sizeof field, "%.8f    ", 0.0);
  } else {
    char sci[64];
    std::snprintf(sci, sizeof sci, "%.8e", static_cast<double>(value));
    const int exponent = std::atoi(std::strchr(sci, 'e') + 1);
    if (exponent >= -1 && exponent < 9)
      std::snprintf(field, sizeof field, "%.*f    ", 8 - exponent, static_cast<double>(value));
    else
      std::snprintf(field, sizeof field, "%.8E", static_cast<double>(value));
  }
  char out[80];
  std::snprintf(out, sizeof out, " %16s", field);
  return out;
}

namespace {
// Mantissa digits and decimal exponent of |value| rounded to `digits` significant digits.
void decimal_digits(double value, int digits, std::string& mantissa, int& exponent) {
  char sci[64];
  std::snprintf(sci, sizeof sci, "%.*e", digits - 1, std::fabs(value));
  mantissa.clear();
  if (!std::strchr(sci, 'e')) { // inf or nan: no digits to give
    mantissa = std::string(static_cast<std::size_t>(digits), '0');
    exponent = 0;
    return;
  }
  for (const char* c = sci; *c && *c != 'e'; ++c)
    if (*c >= '0' && *c <= '9') mantissa += *c;
  exponent = std::atoi(std::strchr(sci, 'e') + 1);
}

std::string exponent_text(int exponent) {
  char buffer[16];
  if (std::abs(exponent) <= 99)
    std::snprintf(buffer, sizeof buffer, "E%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  else
    std::snprintf(buffer, sizeof buffer, "%c%03d", exponent < 0 ? '-' : '+', std::abs(exponent));
  return buffer;
}
} // namespace

// gfortran's E and ES edit of a non-finite value: the word, right-justified in the field.
static std::string fortran_non_finite(double value, std::size_t width) {
  const std::string word = std::isnan(value) ? "NaN" : value > 0 ? "Infinity" : "-Infinity";
  return word.size() < width ? std::string(width - word.size(), ' ') + word : word;
}

std::string es13_7(double value) {
  if (!std::isfinite(value)) return fortran_non_finite(value, 13);
  std::string mantissa;
  int exponent = 0;
  if (value == 0.0) {
    mantissa = "00000000";
  } else {
    decimal_digits(value, 8, mantissa, exponent);
  }
  std::string text(value < 0 ? 1 : 0, '-');
  text += mantissa.substr(0, 1);
  text += '.';
  text += mantissa.substr(1);
  text += exponent_text(exponent);
  if (text.size() < 13) text = std::string(13 - text.size(), ' ') + text;
  return text;
}

std::string e16_8(double value) {
  if (!std::isfinite(value)) return fortran_non_finite(value, 16);
  std::string mantissa;
  int exponent = 0;
  if (value == 0.0) {
    mantissa = "00000000";
    exponent = 0;
  } else {
    decimal_digits(value, 8, mantissa, exponent);
    exponent += 1; // 0.dddddddd form
  }
  std::string text = std::string(value < 0 ? "-" : "") + "0." + mantissa + exponent_text(exponent);
  if (text.size() < 16) text = std::string(16 - text.size(), ' ') + text;
  return text;
}

namespace indat {
bool is_integer_entry(int k) {
  return (k >= 1 && k <= 10) || k == 26 || k == 27 || k == 28 || k == 29 || k == 37 || k == 40 ||
         k == 41 || k == 42 || k == 44 || k == 45 || k == 46 || k == 47;
}
} // namespace indat

std::string format_indat(const Indat& data) {
  std::string out;
  for (int k = 1; k <= Indat::entries; ++k) {
    if (indat::is_integer_entry(k))
      out += list_int(std::llround(data[k]));
    else if (k == indat::dx || k == indat::dy || k == indat::dz)
      out += es13_7(data[k]);
    else
      out += list_real4(static_cast<float>(data[k]));
    out += "\n";
  }
  for (double extra : data.extra_3d) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "   %.16f     \n", extra);
    out += buffer;
  }
  return out;
}

namespace {
void write_text_atomically(const std::string& file, const std::string& text) {
  const std::string temporary = file + ".part";
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw OutputError(file + ": cannot write");
    out << text;
    if (!out) throw OutputError(file + ": write failed");
  }
  std::filesystem::rename(temporary, file);
}

bool parse_number(const std::string& token, double& value) {
  // Fortran accepts D exponents; C++ does not.
  std::string t = token;
  for (char& c : t)
    if (c == 'D' || c == 'd') c = 'E';
  char* end = nullptr;
  value = std::strtod(t.c_str(), &end);
  return end && *end == '\0' && !t.empty() && std::isfinite(value);
}
} // namespace

void write_indat(const Indat& data, const std::string& file) {
  write_text_atomically(file, format_indat(data));
}

Indat read_indat(const std::string& file) {
  check_input_file(file, "an SPHysics INDAT file");
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open INDAT");
  Indat data;
  std::string line;
  int k = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string token;
    if (!(fields >> token)) continue;
    double value = 0;
    if (!parse_number(token, value))
      throw InputError(file + ":" + std::to_string(k + 1) + ": expected a number, got '" + token +
                       "'");
    ++k;
    // Integer entries (flags, counts, intervals) must be whole numbers an int holds.
    if (k <= Indat::entries && indat::is_integer_entry(k) &&
        (!std::isfinite(value) || value != std::floor(value) || std::fabs(value) > 1e9))
      throw InputError(file + ":" + std::to_string(k) + ": expected an integer, got '" + token +
                       "'");
    if (k <= Indat::entries)
      data[k] = value;
    else
      data.extra_3d.push_back(value);
  }
  if (k < Indat::entries)
    throw InputError(file + ": INDAT ends after " + std::to_string(k) + " values, expected " +
                     std::to_string(Indat::entries));
  return data;
}

void write_part(const ParticleSet& particles, int dimension, const std::string& file) {
  std::string text;
  text.reserve(particles.size() * (dimension == 2 ? 113 : 145));
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (dimension == 2) {
      for (double value : {particles.x[i], particles.z[i], particles.u[i], particles.w[i],
                           particles.rho[i], particles.p[i], particles.mass[i]})
        text += e16_8(value);
    } else {
      for (double value :
           {particles.x[i], particles.y[i], particles.z[i], particles.u[i], particles.v[i],
            particles.w[i], particles.rho[i], particles.p[i], particles.mass[i]})
        text += e16_8(value);
    }
    text += "\n";
  }
  write_text_atomically(file, text);
}

ParticleSet read_part(const std::string& file, int dimension, std::size_t np, std::size_t nb,
                      std::size_t nbf) {
  check_input_file(file, "an SPHysics particle file", kMaxParticleInputBytes);
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open particle file");
  const std::size_t columns = dimension == 2 ? 7 : 9;
  ParticleSet out;
  out.dimension = dimension;
  out.reserve(np);
  std::string line;
  std::size_t row = 0;
  double v[9];
  while (row < np && std::getline(in, line)) {
    std::istringstream fields(line);
    std::string token;
    std::size_t c = 0;
    while (c < columns && fields >> token) {
      if (!parse_number(token, v[c]))
        throw InputError(file + ":" + std::to_string(row + 1) + ": column " +
                         std::to_string(c + 1) + ": expected a number, got '" + token + "'");
      ++c;
    }
    if (c == 0) continue;
    if (c < columns || (fields >> token))
      throw InputError(file + ":" + std::to_string(row + 1) + ": expected " +
                       std::to_string(columns) + " columns (" +
                       (dimension == 2 ? "xp zp up wp rhop p pm" : "xp yp zp up vp wp rhop p pm") +
                       ")");
    const ParticleKind kind = row < nbf  ? ParticleKind::FixedBoundary
                              : row < nb ? ParticleKind::MovingBoundary
                                         : ParticleKind::Fluid;
    if (dimension == 2)
      out.push_back(v[0], 0.0, v[1], v[2], 0.0, v[3], v[4], v[5], v[6], 0, kind);
    else
      out.push_back(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], 0, kind);
    ++row;
  }
  if (row < np)
    throw InputError(file + ": ends after " + std::to_string(row) +
                     " particle rows, INDAT says np = " + std::to_string(np));
  return out;
}

void write_matlabin(const Indat& data, const std::string& file) {
  std::string text;
  text += list_int(data.integer(indat::np)) + "\n";
  text += list_real4(static_cast<float>(data[indat::vlx])) + "\n";
  text += list_real4(static_cast<float>(data[indat::vly])) + "\n";
  text += list_real4(static_cast<float>(data[indat::vlz])) + "\n";
  text += list_real4(static_cast<float>(data[indat::out])) + "\n";
  text += list_int(data.integer(indat::nb)) + "\n";
  text += list_int(data.integer(indat::nbf)) + "\n";
  write_text_atomically(file, text);
}

} // namespace intusph::sphysics
