// Sze, Liu & Lo (2004) cantilever strip under an end shear force (src/scene/sze_cantilever.hpp): the tip's load
// path for each bending model and resolution, written to docs/results/sze_cantilever.csv;
// scripts/plot_sze_cantilever.py draws docs/results/sze_cantilever.png from it.
//
//   build/bench/studies/sze_cantilever [--models KL-midedge,GH+03] [--nx 16,32,64] [--out docs/results]

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <bendlab/common/error.hpp>
#include <bendlab/scene/sze_cantilever.hpp>

using namespace bendlab;

int main(int argc, char** argv) {
  std::string models = "KL-midedge,GH+03", resolutions = "16,32,64", out_dir = "docs/results";
  if (argc % 2 == 0) {
    std::cerr << "sze_cantilever: options come in pairs (--models LIST, --nx LIST, --out DIR)\n";
    return 2;
  }
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string arg = argv[i], value = argv[i + 1];
    if (arg == "--models") models = value;
    else if (arg == "--nx") resolutions = value;
    else if (arg == "--out") out_dir = value;
    else {
      std::cerr << "sze_cantilever: unknown option " << arg << " (valid: --models, --nx, --out)\n";
      return 2;
    }
  }
  std::ofstream csv(out_dir + "/sze_cantilever.csv");
  if (!csv) {
    std::cerr << "sze_cantilever: cannot write to " << out_dir << "\n";
    return 2;
  }
  csv << "model,nx,load,minus_u,w,converged\n";
  try {
    std::stringstream model_list(models);
    for (std::string id; std::getline(model_list, id, ',');) {
      std::stringstream nx_list(resolutions);
      for (std::string nx; std::getline(nx_list, nx, ',');) {
        const std::vector<TipPoint> path = sze_cantilever_path(id, std::atoi(nx.c_str()));
        for (const TipPoint& p : path)
          csv << id << ',' << nx << ',' << p.load << ',' << p.minus_u << ',' << p.w << ',' << p.converged << '\n';
        const TipPoint& last = path.back();
        std::cerr << id << " nx = " << nx << ": at P = " << last.load << ": -u = " << last.minus_u
                  << " (ref 3.286), w = " << last.w << " (ref 6.698)\n";
      }
    }
  } catch (const Error& e) {
    std::cerr << "sze_cantilever: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
