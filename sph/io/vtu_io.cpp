#include "sph/io/vtu_io.hpp"

#include "sph/io/error.hpp"

#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <new>
#include <type_traits>

namespace intusph {

namespace {

// Collects VTK error messages instead of letting VTK print them to stderr.
class ErrorCollector : public vtkCommand {
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (message.empty() && data) message = static_cast<const char*>(data);
  }
  std::string message;
};

// VTK's pipeline objects (the executive, readers' parsers) report through the global output
// window and vtkLogger, which print coloured multi-line entries ahead of our one-line message.
// Those reports duplicate what ErrorCollector and the writer's error code already give us,
// so the output window is replaced, once, by one that prints nothing.
class SilentOutputWindow : public vtkOutputWindow {
public:
  static SilentOutputWindow* New();
  vtkTypeMacro(SilentOutputWindow, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char*) override {}
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(SilentOutputWindow);

void silence_vtk_output_window() {
  static const bool silenced = [] {
    vtkOutputWindow::SetInstance(vtkSmartPointer<SilentOutputWindow>::New());
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF); // VTK 9 also logs errors itself
    return true;
  }();
  (void)silenced;
}

vtkSmartPointer<vtkDoubleArray> scalar_array(const char* name, const std::vector<double>& values) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(1);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  return array;
}

std::string first_line(std::string text) {
  const auto end = text.find_first_of("\r\n");
  if (end != std::string::npos) text.resize(end);
  return text;
}

// The cause in a VTK error message, which reads "ERROR: In FILE, line N\nvtkClass (0x...):
// the cause": its last line, without the class and address.
std::string vtk_cause(const std::string& text) {
  std::string line;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find_first_of("\r\n", at), text.size());
    if (text.find_first_not_of(" \t", at) < end) line = text.substr(at, end - at);
    at = end + 1;
  }
  if (const auto cut = line.find("): "); cut != std::string::npos) line.erase(0, cut + 3);
  return line.substr(0, 160);
}

} // namespace

void write_particles_vtu(const ParticleSet& particles, const std::string& file,
                         const std::vector<ExtraField>& extra, const SnapshotInfo& info) {
  silence_vtk_output_window();
  const vtkIdType n = static_cast<vtkIdType>(particles.size());
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, particles.x[i], particles.y[i], particles.z[i]);
  grid->SetPoints(points);

  auto offsets = vtkSmartPointer<vtkTypeInt64Array>::New();
  auto connectivity = vtkSmartPointer<vtkTypeInt64Array>::New();
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i)
    offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i)
    connectivity->SetValue(i, i);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_VERTEX, cells);

  auto velocity = vtkSmartPointer<vtkDoubleArray>::New();
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
    velocity->SetTuple3(i, particles.u[i], particles.v[i], particles.w[i]);
  vtkPointData* data = grid->GetPointData();
  data->AddArray(velocity);
  data->AddArray(scalar_array("density", particles.rho));
  data->AddArray(scalar_array("pressure", particles.p));
  data->AddArray(scalar_array("mass", particles.mass));
  auto phase = vtkSmartPointer<vtkIntArray>::New();
  phase->SetName("phase");
  phase->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
    phase->SetValue(i, particles.phase[i]);
  data->AddArray(phase);
  auto kind = vtkSmartPointer<vtkUnsignedCharArray>::New();
  kind->SetName("kind");
  kind->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
    kind->SetValue(i, particles.kind[i]);
  data->AddArray(kind);
  auto id = vtkSmartPointer<vtkTypeInt64Array>::New();
  id->SetName("id");
  id->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i)
    id->SetValue(i, particles.id[i]);
  data->AddArray(id);
  for (const auto& field : extra) {
    if (!field.flag) {
      data->AddArray(scalar_array(field.name.c_str(), *field.values));
      continue;
    }
    auto flag = vtkSmartPointer<vtkIntArray>::New();
    flag->SetName(field.name.c_str());
    flag->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i)
      flag->SetValue(i, (*field.values)[static_cast<std::size_t>(i)] != 0.0 ? 1 : 0);
    data->AddArray(flag);
  }
  // Field data for ParaView: the time of this file, and the names of the phase ids.
  if (info.time) {
    auto time = vtkSmartPointer<vtkDoubleArray>::New();
    time->SetName("TimeValue");
    time->SetNumberOfValues(1);
    time->SetValue(0, *info.time);
    grid->GetFieldData()->AddArray(time);
  }
  if (!info.phase_names.empty()) {
    auto names = vtkSmartPointer<vtkStringArray>::New();
    names->SetName("phase_names");
    names->SetNumberOfValues(static_cast<vtkIdType>(info.phase_names.size()));
    for (std::size_t k = 0; k < info.phase_names.size(); ++k)
      names->SetValue(static_cast<vtkIdType>(k), info.phase_names[k]);
    grid->GetFieldData()->AddArray(names);
  }

  const std::string temporary = file + ".part";
  auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
  auto errors = vtkSmartPointer<ErrorCollector>::New();
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetFileName(temporary.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();
  // A full disk sets only the writer's error code (no error event), so check it as well.
  const bool failed = writer->Write() != 1 || !errors->message.empty() ||
                      writer->GetErrorCode() != vtkErrorCode::NoError;
  if (failed) {
    std::remove(temporary.c_str());
    const std::string why = !errors->message.empty()
                                ? first_line(errors->message)
                                : vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode());
    throw OutputError(file + ": cannot write VTU file (" + why + ")");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    std::remove(temporary.c_str());
    throw OutputError(file + ": cannot be replaced (" + ec.message() + ")");
  }
}

// VTK trusts an array's compression header: it allocates what the header declares before
// it reads a byte (a corrupted header asks for terabytes) and divides by its block size (a
// zero is a SIGFPE). So every compressed file is checked first, whatever compressor it
// names: the data must be appended raw (the layout intusph writes; UInt32 or UInt64 header
// words), the compressed blocks must lie inside the file, the block size must be non-zero
// and no block may claim more than zlib's largest expansion (1032:1) of its compressed size.
// Compressed data in another encoding (base64, inline binary) is refused: it cannot be
// checked before VTK reads it. Uncompressed files go to VTK as they are.
// An attribute of an XML tag, as VTK's parser reads it (name="value" after white space:
// "versionheader_type" is not "header_type"). Empty when absent.
static std::string tag_attribute(const std::string& tag, const std::string& name) {
  for (auto at = tag.find(name + "=\""); at != std::string::npos;
       at = tag.find(name + "=\"", at + 1)) {
    if (at == 0 || !std::isspace(static_cast<unsigned char>(tag[at - 1]))) continue;
    const auto begin = at + name.size() + 2, end = tag.find('"', begin);
    return tag.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  }
  return {};
}

static void check_appended_headers(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto marker = text.find("<AppendedData encoding=\"raw\">");
  const std::size_t head_end = marker == std::string::npos ? text.size() : marker;
  // The <VTKFile> tag, whose attributes say how the data is laid out.
  const std::size_t tag_begin = std::min(text.find("<VTKFile"), head_end);
  const std::string file_tag =
      text.substr(tag_begin, std::min(text.find('>', tag_begin), head_end) - tag_begin);
  const auto attribute = [&](const std::string& name) { return tag_attribute(file_tag, name); };
  // VTK allocates NumberOfPoints / NumberOfCells / NumberOfTuples entries before it reads
  // them: a count the file cannot hold (24 bytes of coordinates a point, at most 1032:1
  // compressed) is refused.
  double largest_count = 1;
  for (const char* name : {"NumberOfPoints=\"", "NumberOfCells=\"", "NumberOfTuples=\""})
    for (auto at = text.find(name); at != std::string::npos && at < head_end;
         at = text.find(name, at + 1)) {
      const double count = std::strtod(text.c_str() + at + std::strlen(name), nullptr);
      if (!(count >= 0)) // a negative count is a SIGSEGV in VTK
        throw InputError(file + ": not a readable VTU particle file (" +
                         std::string(name, std::strlen(name) - 2) + " is negative)");
      if (count > 43.0 * double(text.size()) + 1000.0)
        throw InputError(file + ": not a readable VTU particle file (" +
                         std::string(name, std::strlen(name) - 2) +
                         " is more than the file can hold)");
      largest_count = std::max(largest_count, count);
    }
  // Each array's type must be one VTK reads (an unknown one in a field-data array is a
  // SIGSEGV in VTK 9.1's reader), and its components times the largest count must fit the
  // file at one byte an entry, 1032:1 compressed (VTK allocates them first: 2^31 components
  // hung it).
  for (const char* element : {"<DataArray", "<Array"})
    for (auto at = text.find(element); at < head_end; at = text.find(element, at + 1)) {
      const std::size_t end = std::min(text.find('>', at), head_end);
      const std::string tag = text.substr(at, end - at);
      static const std::array<std::string, 14> kTypes = {
          "Int8",   "UInt8",   "Int16",   "UInt16", "Int32", "UInt32", "Int64",
          "UInt64", "Float32", "Float64", "String", "Char",  "Bit",    "IdType"};
      if (std::find(kTypes.begin(), kTypes.end(), tag_attribute(tag, "type")) == kTypes.end())
        throw InputError(file + ": not a readable VTU particle file (an array of unknown type '" +
                         echoed(tag_attribute(tag, "type").substr(0, 20)) + "')");
      const std::string components = tag_attribute(tag, "NumberOfComponents");
      const double count = components.empty() ? 1.0 : std::strtod(components.c_str(), nullptr);
      if (!(count >= 1)) // a negative count aborted VTK
        throw InputError(file + ": not a readable VTU particle file (an array of " +
                         echoed(components.substr(0, 20)) + " components)");
      if (count * largest_count > 1032.0 * double(text.size()) + 1000.0)
        throw InputError(file + ": not a readable VTU particle file (an array of " +
                         echoed(components.substr(0, 20)) +
                         " components is more than the file can hold)");
    }
  // Every offset is a number, in digits (VTK reads "-inf" as one and crashes), within the
  // file, and larger than the one before: arrays whose data overlap crashed VTK (a string
  // array read from another array's bytes).
  std::vector<std::uint64_t> offsets;
  for (auto at = text.find("offset=\""); at < head_end; at = text.find("offset=\"", at + 1)) {
    std::size_t digit = at + 8;
    while (digit < head_end && std::strchr(" \t\n\r", text[digit]) != nullptr)
      ++digit;
    const std::size_t end = text.find_first_not_of("0123456789", digit);
    if (end == digit || end >= head_end || text[end] != '"' || end - digit > 19)
      throw InputError(file +
                       ": not a readable VTU particle file (an array's offset is not a number)");
    offsets.push_back(std::strtoull(text.c_str() + digit, nullptr, 10));
    if (offsets.back() > text.size())
      throw InputError(file + ": not a readable VTU particle file (truncated: an array's data "
                              "lies past the end of the file)");
    if (offsets.size() > 1 && offsets.back() <= offsets[offsets.size() - 2])
      throw InputError(file + ": not a readable VTU particle file (two arrays' data overlap: "
                              "their offsets do not increase)");
  }
  if (attribute("compressor").empty()) return; // not compressed: VTK reads it as it is
  if (marker == std::string::npos || text.find("format=\"binary\"") < head_end)
    throw InputError(file +
                     ": compressed VTU data that is not appended raw (intusph reads "
                     "compressed files in the layout it writes; save this one uncompressed)");
  // Where VTK starts the data: past white space after the tag, one character further (the
  // '_' that must stand there; VTK skips whatever does).
  std::size_t data = marker + std::strlen("<AppendedData encoding=\"raw\">");
  while (data < text.size() && std::strchr(" \t\n\r", text[data]) != nullptr)
    ++data;
  if (data >= text.size() || text[data] != '_')
    throw InputError(file + ": not a readable VTU particle file (its appended data does not "
                            "start with '_')");
  const std::size_t base = data + 1, size = text.size();
  const std::size_t w = attribute("header_type") == "UInt64" ? 8 : 4; // VTK's default: UInt32
  const auto word = [&](std::size_t at) {
    if (at > size || size - at < w) throw InputError(file + ": truncated appended data");
    if (w == 8) {
      std::uint64_t v = 0;
      std::memcpy(&v, text.data() + at, sizeof v);
      return v;
    }
    std::uint32_t v = 0;
    std::memcpy(&v, text.data() + at, sizeof v);
    return std::uint64_t{v};
  };
  const auto corrupt = [&] {
    throw InputError(file + ": not a readable VTU particle file (a data block's size is corrupt)");
  };
  for (std::size_t k = 0; k < offsets.size(); ++k) {
    const std::uint64_t offset = offsets[k];
    if (offset > size - base) corrupt();
    // Where this array's data must end: the next array's start, or the file's end.
    const std::uint64_t data_end = k + 1 < offsets.size() ? base + offsets[k + 1] : size;
    const std::size_t header = base + static_cast<std::size_t>(offset);
    const std::uint64_t blocks = word(header), block_size = word(header + w),
                        last_size = word(header + 2 * w);
    if (blocks > (size - header) / w) corrupt();
    // VTK sizes its block buffer from these even for an empty array.
    if (block_size == 0 || block_size > (std::uint64_t{1} << 30) || last_size > block_size)
      corrupt();
    // An empty array has no blocks and an empty last block; no blocks but a last block of
    // data makes VTK read block 0 from a null buffer (SIGSEGV in vtkXMLDataParser::ReadBlock).
    if (blocks == 0) {
      if (last_size != 0) corrupt();
      continue;
    }
    std::uint64_t compressed_total = 0, largest = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t c = word(header + 3 * w + w * b);
      if (c > size) corrupt();
      compressed_total += c, largest = std::max(largest, c);
    }
    // block_size is the nominal size of a full block (32768), even when one shorter block
    // holds everything; last_size is the last block's (0: full).
    const std::uint64_t expanded = 1032 * largest + 64;
    if (compressed_total > size || (blocks > 1 && block_size > expanded) ||
        (last_size > 0 ? last_size : block_size) > expanded ||
        header + 3 * w + w * blocks + compressed_total > data_end)
      corrupt();
  }
}

std::vector<double> read_vtu_scalar(const std::string& file, const std::string& name) {
  if (!std::filesystem::exists(file)) throw InputError(file + ": particle file not found");
  check_input_file(file, "a VTU particle file", kMaxParticleInputBytes);
  check_appended_headers(file);
  silence_vtk_output_window();
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  auto errors = vtkSmartPointer<ErrorCollector>::New();
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!errors->message.empty() || !grid)
    throw InputError(file + ": not a readable VTU particle file (" + vtk_cause(errors->message) +
                     ")");
  vtkDataArray* array = grid->GetPointData()->GetArray(name.c_str());
  if (!array || array->GetNumberOfComponents() != 1)
    throw InputError(file + ": no scalar point array '" + name + "'");
  std::vector<double> out(static_cast<std::size_t>(array->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    out[static_cast<std::size_t>(i)] = array->GetTuple1(i);
  return out;
}

ParticleSet read_particles_vtu(const std::string& file, int dimension) {
  if (!std::filesystem::exists(file)) throw InputError(file + ": particle file not found");
  check_input_file(file, "a VTU particle file", kMaxParticleInputBytes);
  check_appended_headers(file);
  silence_vtk_output_window();
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  auto errors = vtkSmartPointer<ErrorCollector>::New();
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  try {
    reader->Update();
  } catch (const std::bad_alloc&) {
    // A corrupted compression header declares a block of petabytes; VTK allocates it.
    throw InputError(file + ": not a readable VTU particle file (a data block's size is corrupt)");
  }
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!errors->message.empty() || !grid || !grid->GetPoints())
    throw InputError(file + ": not a readable VTU particle file (" +
                     vtk_cause(errors->message.empty() ? "no points" : errors->message) + ")");
  const vtkIdType n = grid->GetNumberOfPoints();
  vtkPointData* data = grid->GetPointData();
  auto need = [&](const char* name, int components) {
    vtkDataArray* array = data->GetArray(name);
    if (!array) throw InputError(file + ": missing point array '" + std::string(name) + "'");
    if (array->GetNumberOfComponents() != components || array->GetNumberOfTuples() != n)
      throw InputError(file + ": point array '" + std::string(name) + "' has the wrong size");
    return array;
  };
  vtkDataArray* velocity = need("velocity", 3);
  vtkDataArray* density = need("density", 1);
  vtkDataArray* pressure = need("pressure", 1);
  vtkDataArray* mass = need("mass", 1);
  vtkDataArray* phase = need("phase", 1);
  vtkDataArray* kind = need("kind", 1);
  vtkDataArray* id = data->GetArray("id");

  // Field by field, each VTK array released once copied: the grid and the set are never
  // both held in full (that peak would set the run's memory per particle).
  const auto count = static_cast<std::size_t>(n);
  ParticleSet out;
  out.dimension = dimension;
  out.kind.resize(count);
  for (vtkIdType i = 0; i < n; ++i) {
    const int k = static_cast<int>(kind->GetTuple1(i));
    if (k < 0 || k > 2)
      throw InputError(file + ": particle " + std::to_string(i) + " has kind " + std::to_string(k) +
                       " (expected 0 fluid, 1 fixed, 2 moving)");
    out.kind[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(k);
  }
  grid->SetCells(VTK_VERTEX, vtkSmartPointer<vtkCellArray>::New()); // the vertex cells
  const auto release = [&](const char* name) { data->RemoveArray(name); };
  release("kind");
  out.x.resize(count), out.y.resize(count), out.z.resize(count);
  for (vtkIdType i = 0; i < n; ++i) {
    double point[3];
    grid->GetPoint(i, point);
    const auto r = static_cast<std::size_t>(i);
    out.x[r] = point[0], out.y[r] = point[1], out.z[r] = point[2];
  }
  grid->SetPoints(nullptr);
  out.u.resize(count), out.v.resize(count), out.w.resize(count);
  for (vtkIdType i = 0; i < n; ++i) {
    const double* vel = velocity->GetTuple3(i);
    const auto r = static_cast<std::size_t>(i);
    out.u[r] = vel[0], out.v[r] = vel[1], out.w[r] = vel[2];
  }
  release("velocity");
  const auto scalar = [&](vtkDataArray* array, const char* name, auto& to) {
    to.resize(count);
    for (vtkIdType i = 0; i < n; ++i)
      to[static_cast<std::size_t>(i)] =
          static_cast<std::decay_t<decltype(to[0])>>(array->GetTuple1(i));
    release(name);
  };
  scalar(density, "density", out.rho);
  scalar(pressure, "pressure", out.p);
  scalar(mass, "mass", out.mass);
  scalar(phase, "phase", out.phase);
  out.id.resize(count);
  for (std::size_t i = 0; i < count; ++i)
    out.id[i] = static_cast<std::int64_t>(i);
  if (id) scalar(id, "id", out.id);
  return out;
}

void write_pvd(const std::string& file,
               const std::vector<std::pair<double, std::string>>& entries) {
  const std::string temporary = file + ".part";
  {
    std::ofstream out(temporary);
    if (!out) throw OutputError(file + ": cannot write");
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n";
    out << std::setprecision(17);
    for (const auto& [time, name] : entries)
      out << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << name
          << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    if (!out) throw OutputError(file + ": write failed");
  }
  std::filesystem::rename(temporary, file);
}

void write_pvtu(const std::string& file, const std::vector<std::string>& pieces,
                const std::vector<ExtraField>& extra) {
  const std::string temporary = file + ".part";
  {
    std::ofstream out(temporary);
    if (!out) throw OutputError(file + ": cannot write");
    // The arrays and types write_particles_vtu writes, in its order.
    out << "<?xml version=\"1.0\"?>\n"
           "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt64\">\n"
           "  <PUnstructuredGrid GhostLevel=\"0\">\n"
           "    <PPointData>\n"
           "      <PDataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\"/>\n"
           "      <PDataArray type=\"Float64\" Name=\"density\"/>\n"
           "      <PDataArray type=\"Float64\" Name=\"pressure\"/>\n"
           "      <PDataArray type=\"Float64\" Name=\"mass\"/>\n"
           "      <PDataArray type=\"Int32\" Name=\"phase\"/>\n"
           "      <PDataArray type=\"UInt8\" Name=\"kind\"/>\n"
           "      <PDataArray type=\"Int64\" Name=\"id\"/>\n";
    for (const auto& field : extra)
      out << "      <PDataArray type=\"" << (field.flag ? "Int32" : "Float64") << "\" Name=\""
          << field.name << "\"/>\n";
    out << "    </PPointData>\n"
           "    <PPoints>\n"
           "      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
           "    </PPoints>\n";
    for (const auto& piece : pieces)
      out << "    <Piece Source=\"" << piece << "\"/>\n";
    out << "  </PUnstructuredGrid>\n</VTKFile>\n";
    if (!out) throw OutputError(file + ": write failed");
  }
  std::filesystem::rename(temporary, file);
}

} // namespace intusph
