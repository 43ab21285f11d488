// intusph-gen: the SPHysicsGen analogue. Reads a case (native YAML, or an original
// SPHysicsGen_2D answer file) and writes a run directory: params.yaml (INDAT analogue),
// particles.vtu (IPART analogue), and with --format sphysics also INDAT, IPART, matlabin.
#include "gen/case_spec.hpp"
#include "gen/geometry.hpp"
#include "gen/sphysics_answers.hpp"
#include "sph/io/command_line.hpp"
#include "sph/io/error.hpp"
#include "sph/io/material_inputs.hpp"
#include "sph/io/parameter_schema.hpp"
#include "sph/io/run_directory.hpp"
#include "sph/io/sphysics_format.hpp"
#include "sph/io/vtu_io.hpp"

#include <CLI/CLI.hpp>
#include <new>

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>

using namespace intusph;

namespace {

void print_summary(const Params& prm, const gen::CaseSpec& spec, double seconds) {
  std::printf("case %s: %d-D, spacing %g m, h %g m, kernel %s, lattice %s\n", prm.case_name.c_str(),
              prm.dimension, prm.spacing, prm.h, to_string(prm.kernel).c_str(),
              to_string(prm.lattice).c_str());
  for (const auto& ph : prm.phases)
    std::printf(
        "  phase %-10s %9zu fluid particles  (rho0 %g kg/m^3, c0 %g m/s, particle mass %.6g kg)\n",
        ph.name.c_str(), ph.fluid_particles, ph.rho0, ph.sound_speed, ph.particle_mass);
  if (spec.coating.present)
    std::printf("  coating          %9zu nuclei of radius %g m in a %g m layer (%.4g per m^%d; "
                "%.4g asked)\n",
                spec.coating.sites.size(), spec.coating.radius, spec.coating.dft,
                spec.coating.placed_density, prm.dimension, spec.coating.density);
  std::printf("  fixed boundary   %9zu particles\n", prm.fixed_boundary_particles);
  if (prm.moving_boundary_particles)
    std::printf("  moving boundary  %9zu particles\n", prm.moving_boundary_particles);
  std::printf("  total            %9zu particles, generated in %.3f s\n", prm.total_particles,
              seconds);
}

// The case as it was generated: the file itself, or with --set overrides the document they
// produced, headed by the command (the original's comments are not kept then).
void write_case_copy(const std::string& case_file, const gen::CaseSpec& spec,
                     const std::vector<std::string>& overrides, const std::string& target) {
  if (overrides.empty()) {
    std::filesystem::copy_file(case_file, target);
    return;
  }
  YAML::Node document = YAML::Clone(spec.document);
  // Overridden values carry the reader's --set tag; the copy is plain YAML.
  std::function<void(YAML::Node)> untag = [&](YAML::Node node) {
    if (node.Tag() == "!intusph-set") node.SetTag("?");
    if (node.IsMap() || node.IsSequence())
      for (auto it = node.begin(); it != node.end(); ++it)
        untag(node.IsMap() ? it->second : *it);
  };
  untag(document);
  std::string command = "case " + case_file + " with";
  for (const auto& o : overrides)
    command += " --set " + o;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment(command + " (written by intusph-gen; the original's comments are "
                                 "not kept)");
  out << document;
  std::ofstream stream(target);
  stream << out.c_str() << "\n";
  if (!stream) throw OutputError(target + ": write failed");
}

// The tables and fire curves a thermal case names are read now, so a bad one fails here
// (one line naming its file); the reference values params.yaml records (nu, sigma) are their
// values at the initial temperature.
void resolve_material_references(Params& prm) {
  const MaterialInputs in = load_material_inputs(prm);
  const double T0 = prm.thermal.initial_temperature;
  for (std::size_t p = 0; p < prm.phases.size(); ++p)
    if (in.viscosity_varies[p])
      prm.phases[p].viscosity = in.dynamic_viscosity[p].at(T0) / prm.phases[p].rho0;
  for (std::size_t k = 0; k < prm.surface_tension.size(); ++k)
    if (!prm.surface_tension[k].table.empty()) prm.surface_tension[k].sigma = in.sigma[k].at(T0);
}

// The run directory holds a copy of every table and tabulated curve it reads (tables/), so it
// stays self-describing and a restart reads what the run started with; params.yaml names the
// copies relative to the run directory.
void copy_tables(Params& prm, const StagedDirectory& out) {
  std::map<std::string, std::string> copied; // source path -> name in tables/
  for (auto& [what, path] : table_files(prm)) {
    const std::filesystem::path source = *path;
    auto known = copied.find(source.string());
    if (known == copied.end()) {
      std::string name = source.filename().string();
      for (int k = 2; std::any_of(copied.begin(), copied.end(),
                                  [&](const auto& c) { return c.second == "tables/" + name; });
           ++k)
        name = source.stem().string() + "_" + std::to_string(k) + source.extension().string();
      std::filesystem::create_directories(out.path() / "tables");
      std::error_code ec;
      std::filesystem::copy_file(source, out.path() / "tables" / name, ec);
      if (ec) throw OutputError((out.path() / "tables" / name).string() + ": cannot copy " + what);
      known = copied.emplace(source.string(), "tables/" + name).first;
    }
    *path = known->second;
  }
}

} // namespace

namespace {
int run_main(int argc, char** argv);
}

int main(int argc, char** argv) {
  return intusph::checked_stdout("intusph-gen", run_main(argc, argv));
}

namespace {
int run_main(int argc, char** argv) {
  clean_up_on_interrupt("intusph-gen");
  CLI::App app{
      "intusph-gen: generate an SPH run directory from a case file (the SPHysicsGen analogue).\n"
      "Writes RUNDIR/params.yaml (every solver parameter, resolved) and RUNDIR/particles.vtu\n"
      "(initial particles, ParaView-readable). RUNDIR is replaced only when generation succeeds,\n"
      "and only if it is an earlier intusph run directory (or with --force).\n"
      "Exit status: 0 written, 2 bad input, 4 an output could not be written, 130 interrupted\n"
      "(in each failure RUNDIR is left as it was and no staging folder remains)."};
  std::string case_file, answers_file, run_dir, format = "native";
  app.add_option("case", case_file, "case file (cases/NAME/case.yaml)");
  app.add_option("--from-sphysics", answers_file,
                 "original SPHysicsGen_2D answer file (e.g. Case1.txt) instead of a case.yaml");
  app.add_option("-o,--output", run_dir, "run directory to write")->required();
  app.add_option("--format", format,
                 "native: params.yaml + particles.vtu; sphysics: also INDAT, IPART, matlabin "
                 "(single-phase cases)")
      ->check(CLI::IsMember({"native", "sphysics"}));
  std::size_t max_particles = gen::kDefaultMaxParticles;
  app.add_option("--max-particles", max_particles,
                 "refuse cases estimated above this many particles (default 50 million)")
      ->check(at_least(1));
  std::vector<std::string> overrides;
  app.add_option("--set", overrides,
                 "KEY=VALUE: override a case.yaml key before it is read (repeatable), e.g.\n"
                 "--set spacing=0.001 --set time.end=0.2 --set phases.1.sound_speed=30\n"
                 "(list entries by index from 0); checked like the file, against the schema")
      ->take_all();
  app.add_flag_callback(
      "--list-keys",
      [] {
        print_schema(std::cout);
        std::cout.flush();
        // A failed write (a full disk, /dev/full) is exit 4 with one line, not exit 0.
        if (!std::cout) {
          std::fprintf(stderr, "intusph-gen: error: standard output: write failed\n");
          std::exit(4);
        }
        throw CLI::Success();
      },
      "print every case.yaml and params.yaml key (type, unit, range, default, files, "
      "description) and exit");
  bool force = false;
  app.add_flag("--force", force,
               "replace RUNDIR even if it is not an earlier intusph run directory (by default "
               "only a folder intusph-gen wrote, marked by .intusph-run, is replaced)");
  if (const auto stop = parse_command_line(app, argc, argv, "intusph-gen")) return *stop;

  try {
    if (run_dir.empty()) throw InputError("-o: expected the run directory to write, got ''");
    if (case_file.empty() == answers_file.empty())
      throw InputError("give exactly one of CASE.yaml or --from-sphysics ANSWERS (see --help)");
    const auto start = std::chrono::steady_clock::now();
    // The input is read and checked first, so that a bad case is reported as such; the run
    // directory is then staged (refused if it is something other than an earlier run).
    Params prm;
    ParticleSet particles;
    sphysics::Indat indat;
    gen::CaseSpec spec;
    if (!case_file.empty()) {
      spec = gen::read_case(case_file, overrides);
      particles = gen::build_particles(spec, max_particles);
      prm = spec.params;
      resolve_material_references(prm);
      if (format == "sphysics") {
        if (prm.phases.size() != 1)
          throw InputError(
              case_file + ": --format sphysics needs a single-phase case (SPHysics has one fluid)");
        indat = sphysics::indat_from_params(prm);
      }
    } else {
      if (!overrides.empty())
        throw InputError("--set overrides keys of a case.yaml, not of an SPHysics answer file");
      gen::SphysicsCase sc = gen::read_sphysics_answers(answers_file, max_particles);
      if (sc.coincident > 0)
        std::fprintf(stderr,
                     "intusph-gen: warning: %s: %zu fluid particles sit on another (the original "
                     "fills every region from the floor up, so overlapping regions hold them "
                     "twice); they run, but their separation starts from round-off\n",
                     answers_file.c_str(), sc.coincident);
      particles = std::move(sc.particles);
      prm = sc.params;
      prm.case_name = std::filesystem::path(answers_file).stem().string();
      indat = sc.indat;
    }
    StagedDirectory out(run_dir, force);
    copy_tables(prm, out);
    if (!case_file.empty())
      write_case_copy(case_file, spec, overrides, out.file("case.yaml"));
    else
      std::filesystem::copy_file(answers_file, out.file("answers.txt"));
    write_params(prm, out.file("params.yaml"));
    write_particles_vtu(particles, out.file("particles.vtu"));
    if (format == "sphysics") {
      sphysics::write_indat(indat, out.file("INDAT"));
      sphysics::write_part(particles, prm.dimension, out.file("IPART"));
      sphysics::write_matlabin(indat, out.file("matlabin"));
    }
    out.commit();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    print_summary(prm, spec, seconds);
    std::printf("  wrote %s\n", run_dir.c_str());
    return 0;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "intusph-gen: error: the case needs more memory than this machine can "
                         "give (lower --max-particles, or use a coarser spacing)\n");
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "intusph-gen: error: %s\n", e.what());
    return 4;
  } catch (const InputError& e) {
    std::fprintf(stderr, "intusph-gen: error: %s\n", e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // The path and the system's reason, not the library's own text.
    std::fprintf(stderr, "intusph-gen: error: %s: %s\n", e.path1().string().c_str(),
                 e.code().message().c_str());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "intusph-gen: error: %s\n", e.what());
    return 2;
  }
}
} // namespace
