// Sze, Liu & Lo (2004) cantilever strip under an end shear force (src/scene/sze_benchmarks.hpp): the tip's load
// path for each bending model and resolution, written to docs/results/sze_cantilever.csv, and the tabulated
// reference paths of both problems (sze_cantilever_reference, sze_slit_annulus_reference) to sze_reference.csv;
// scripts/plot_sze_cantilever.py draws docs/results/sze_cantilever.png from them.
//
//   build/bench/studies/sze_cantilever [--models KL-midedge,COS00,GH+03] [--nx 16,32,64] [--slit 4x32,8x64]
//                                      [--out docs/results]      (--help: the options; exit 2 on bad ones)
//
// Also the slit annular plate (sze_slit_annulus_path) at each n_radial x n_around of --slit, written to
// docs/results/sze_slit_annulus.csv ("--slit none" skips it).

#include <algorithm>
#include <cmath>
#include <charconv>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include <bendlab/common/error.hpp>
#include <bendlab/energies/registry.hpp>
#include <bendlab/scene/sze_benchmarks.hpp>

using namespace bendlab;

int main(int argc, char** argv) {
  std::vector<std::string> models{"KL-midedge", "COS00", "GH+03"}, slit{"4x32", "8x64"};
  std::vector<int> resolutions{16, 32, 64};
  std::string out_dir = "docs/results";
  CLI::App app{"Sze, Liu & Lo (2004): the cantilever strip's and the slit annular plate's load paths per bending "
               "model and mesh, written as CSV (docs/results/README.md)"};
  app.add_option("--models", models, "bending model ids (comma-separated)")->delimiter(',')->capture_default_str();
  app.add_option("--nx", resolutions, "cantilever: cells along the strip (comma-separated)")
      ->delimiter(',')
      ->check(CLI::Range(1, 4096))
      ->capture_default_str();
  app.add_option("--slit", slit, "slit annulus: N_RADIALxN_AROUND meshes (comma-separated), or none")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--out", out_dir, "directory of the CSV files")->check(CLI::ExistingDirectory)->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // 2: bad input, as the bendlab tool
  }
  try {
    for (const std::string& id : models) find_model(id);
  } catch (const ParameterError& e) {
    std::cerr << "sze_cantilever: --models: " << e.what() << "\n";
    return 2;
  }
  if (slit == std::vector<std::string>{"none"}) slit.clear();
  std::vector<std::pair<int, int>> slit_meshes;
  for (const std::string& mesh : slit) {
    const auto whole_int = [](std::string_view text, int& value) {
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
      return ec == std::errc() && end == text.data() + text.size() && value >= 1;
    };
    const std::size_t x = mesh.find('x');
    int nr = 0, na = 0;
    if (x == std::string::npos || !whole_int(std::string_view(mesh).substr(0, x), nr) ||
        !whole_int(std::string_view(mesh).substr(x + 1), na)) {
      std::cerr << "sze_cantilever: --slit: '" << mesh << "' is not N_RADIALxN_AROUND with both >= 1 (e.g. 4x32), "
                << "nor none\n";
      return 2;
    }
    slit_meshes.emplace_back(nr, na);
  }
  std::ofstream csv(out_dir + "/sze_cantilever.csv");
  if (!csv) {
    std::cerr << "sze_cantilever: cannot write to " << out_dir << "\n";
    return 2;
  }
  csv << "model,nx,load,minus_u,w,converged\n";
  {
    std::ofstream ref(out_dir + "/sze_reference.csv");
    ref << "problem,load,first,second\n";  // cantilever: P, -u, w; slit annulus: P, W_A, W_B
    for (const SzeReferencePoint& r : sze_cantilever_reference())
      ref << "cantilever," << 4.0 * r.load_fraction << ',' << r.first << ',' << r.second << '\n';
    for (const SzeReferencePoint& r : sze_slit_annulus_reference())
      ref << "slit-annulus," << 0.8 * r.load_fraction << ',' << r.first << ',' << r.second << '\n';
  }
  try {
    for (const std::string& id : models) {
      for (const int nx : resolutions) {
        const std::vector<TipPoint> path = sze_cantilever_path(id, nx);
        for (const TipPoint& p : path)
          csv << id << ',' << nx << ',' << p.load << ',' << p.minus_u << ',' << p.w << ',' << p.converged << '\n';
        double worst = 0.0;  // largest |computed - reference| along the path, relative to the P_max value
        for (const TipPoint& p : path) {
          const SzeReferencePoint r = interpolate_reference(sze_cantilever_reference(), p.load / 4.0);
          worst = std::max({worst, std::abs(p.minus_u - r.first) / 3.286, std::abs(p.w - r.second) / 6.698});
        }
        std::cerr << id << " nx = " << nx << ": largest deviation along the path " << 100.0 * worst
                  << " % of the P_max value\n";
        const TipPoint& last = path.back();
        std::cerr << id << " nx = " << nx << ": at P = " << last.load << ": -u = " << last.minus_u
                  << " (ref 3.286), w = " << last.w << " (ref 6.698)\n";
      }
    }
    if (!slit_meshes.empty()) {
      std::ofstream slit_csv(out_dir + "/sze_slit_annulus.csv");
      slit_csv << "model,n_radial,n_around,load,w_a,w_b,converged\n";
      for (const std::string& id : models) {
        for (const auto& [nr, na] : slit_meshes) {
          const std::string res = std::to_string(nr) + "x" + std::to_string(na);
          const std::vector<SlitPlatePoint> path = sze_slit_annulus_path(id, nr, na);
          double worst = 0.0;
          for (const SlitPlatePoint& p : path) {
            const SzeReferencePoint r = interpolate_reference(sze_slit_annulus_reference(), p.load / 0.8);
            worst = std::max({worst, std::abs(p.w_a - r.first) / 13.891, std::abs(p.w_b - r.second) / 17.528});
          }
          std::cerr << id << " slit " << res << ": largest deviation along the path " << 100.0 * worst
                    << " % of the P_max value\n";
          for (const SlitPlatePoint& p : path)
            slit_csv << id << ',' << nr << ',' << na << ',' << p.load << ',' << p.w_a << ',' << p.w_b << ','
                     << p.converged << '\n';
          std::cerr << id << " slit " << res << ": at P = " << path.back().load << ": W_A = " << path.back().w_a
                    << " (ref 13.891), W_B = " << path.back().w_b << " (ref 17.528)"
                    << (path.back().converged ? "" : " NOT CONVERGED") << "\n";
        }
      }
    }
  } catch (const Error& e) {
    std::cerr << "sze_cantilever: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
