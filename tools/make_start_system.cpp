// Generates the stored start system of the all-solutions solver by monodromy:
//   make_start_system OUTPUT.cpp [seed [real_spread imag_spread]]
// (the spreads, when given, draw anchors as real_spread N(0,1) + i imag_spread N(0,1) instead of
// standard complex normals; we measured no speed difference, the shipped file uses the default).
// 1. Random complex anchors, a random complex pose x0 and lengths chosen so that x0 solves the
//    system: one solution of a generic instance P0.
// 2. Monodromy loops P0 -> P1 -> P2 -> P0 through random complex instances, tracking every known
//    solution; each loop permutes the solutions, so new ones appear. Stop at 40 (the generic
//    count) once a few more loops find nothing new.
// 3. Write a C++ file with the parameters and solutions as exact hexadecimal floating literals.

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "hexapod/all_solutions/homotopy.hpp"

using namespace hexapod::all_solutions;

namespace {

std::mt19937_64 rng;

Complex random_complex() {
  std::normal_distribution<double> n(0.0, 1.0);
  return Complex(n(rng), n(rng)) / std::sqrt(2.0);
}

double real_spread = -1.0, imag_spread = 0.3;  // < 0: plain complex normal parameters

StudyParameters random_parameters() {
  StudyParameters P;
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.2, 1.0);
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (real_spread < 0) {
        P.base[i][k] = random_complex();
        P.platform[i][k] = random_complex();
      } else {
        P.base[i][k] = Complex(real_spread * n(rng), imag_spread * n(rng));
        P.platform[i][k] = Complex(real_spread * n(rng), imag_spread * n(rng));
      }
    }
    P.length_sq[i] = real_spread < 0 ? 1.0 + random_complex() : Complex(u(rng), imag_spread * n(rng));
  }
  return P;
}

// Quaternion product a * b.
void qmul(const Complex* a, const Complex* b, Complex* out) {
  out[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  out[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  out[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  out[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

bool is_new(const std::vector<StudyVector>& known, const StudyVector& x) {
  for (const StudyVector& y : known)
    if ((x - y).norm() <= 1e-6 * (1.0 + y.norm())) return false;
  return true;
}

void print_complex(FILE* f, Complex z) { std::fprintf(f, "{%a, %a}", z.real(), z.imag()); }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s OUTPUT.cpp [seed]\n", argv[0]);
    return 2;
  }
  rng.seed(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 20261213ULL);
  if (argc > 4) {
    real_spread = std::atof(argv[3]);
    imag_spread = std::atof(argv[4]);
  }
  StartSystem S;
  S.parameters = random_parameters();
  for (int k = 0; k < 8; ++k) S.chart[k] = random_complex();
  // A random complex pose: e, t; g = t e satisfies the Study quadric.
  StudyVector x0;
  Complex e[4], t[4] = {0.0, random_complex(), random_complex(), random_complex()}, g[4];
  for (Complex& c : e) c = random_complex();
  qmul(t, e, g);
  for (int k = 0; k < 4; ++k) {
    x0[k] = e[k];
    x0[4 + k] = g[k];
  }
  x0 /= S.chart.cwiseProduct(x0).sum();
  // Choose L_i^2 so that x0 solves every leg equation (length_sq = 0 gives w.w, then divide).
  StudyParameters P = S.parameters;
  for (int i = 0; i < 6; ++i) P.length_sq[i] = 0.0;
  const StudyVector F0 = evaluate(P, S.chart, x0);
  const Complex ee = x0.head<4>().cwiseProduct(x0.head<4>()).sum();
  for (int i = 0; i < 6; ++i) S.parameters.length_sq[i] = F0[1 + i] / ee;
  std::fprintf(stderr, "residual of the seed solution: %.3g\n", evaluate(S.parameters, S.chart, x0).norm());
  S.solutions.push_back(x0);

  PathTrackerOptions options;
  options.initial_step = 0.02;
  int quiet_loops = 0;
  for (int loop = 0; loop < 200 && quiet_loops < 5; ++loop) {
    const StudyParameters P1 = random_parameters(), P2 = random_parameters();
    const Complex g1 = random_complex(), g2 = random_complex(), g3 = random_complex();
    const std::size_t before = S.solutions.size();
    const std::vector<StudyVector> known = S.solutions;
    for (const StudyVector& x : known) {
      PathResult a = track_path(S.parameters, P1, S.chart, g1, x, options);
      if (a.end != PathEnd::Finite) continue;
      PathResult b = track_path(P1, P2, S.chart, g2, a.x, options);
      if (b.end != PathEnd::Finite) continue;
      PathResult c = track_path(P2, S.parameters, S.chart, g3, b.x, options);
      if (c.end != PathEnd::Finite) continue;
      if (is_new(S.solutions, c.x)) S.solutions.push_back(c.x);
    }
    std::fprintf(stderr, "loop %d: %zu solutions\n", loop, S.solutions.size());
    quiet_loops = (S.solutions.size() == before && S.solutions.size() >= static_cast<std::size_t>(kGenericSolutionCount))
                      ? quiet_loops + 1
                      : 0;
  }
  if (S.solutions.size() != static_cast<std::size_t>(kGenericSolutionCount)) {
    std::fprintf(stderr, "expected %d solutions, found %zu: try another seed\n", kGenericSolutionCount,
                 S.solutions.size());
    return 1;
  }
  FILE* f = std::fopen(argv[1], "w");
  if (!f) {
    std::perror(argv[1]);
    return 1;
  }
  std::fprintf(f,
               "// GENERATED by tools/make_start_system (seed %s); do not edit. Regenerate with\n"
               "//   build/tools/make_start_system cpp/src/all_solutions/start_system.cpp [seed]\n"
               "// A generic complex instance of the 6-6 forward kinematics and its 40 solutions.\n\n"
               "#include \"hexapod/all_solutions/start_system.hpp\"\n\n"
               "namespace hexapod::all_solutions {\nnamespace {\n\n"
               "StartSystem make() {\n  StartSystem S;\n",
               argc > 2 ? argv[2] : "20261213");
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k) {
      std::fprintf(f, "  S.parameters.base[%d][%d] = Complex", i, k);
      print_complex(f, S.parameters.base[i][k]);
      std::fprintf(f, ";\n  S.parameters.platform[%d][%d] = Complex", i, k);
      print_complex(f, S.parameters.platform[i][k]);
      std::fprintf(f, ";\n");
    }
    std::fprintf(f, "  S.parameters.length_sq[%d] = Complex", i);
    print_complex(f, S.parameters.length_sq[i]);
    std::fprintf(f, ";\n");
  }
  std::fprintf(f, "  S.chart << ");
  for (int k = 0; k < 8; ++k) {
    std::fprintf(f, "%sComplex", k ? ", " : "");
    print_complex(f, S.chart[k]);
  }
  std::fprintf(f, ";\n  static const double data[%d][16] = {\n", kGenericSolutionCount);
  for (const StudyVector& x : S.solutions) {
    std::fprintf(f, "      {");
    for (int k = 0; k < 8; ++k) std::fprintf(f, "%s%a, %a", k ? ", " : "", x[k].real(), x[k].imag());
    std::fprintf(f, "},\n");
  }
  std::fprintf(f,
               "  };\n  for (const auto& row : data) {\n    StudyVector x;\n"
               "    for (int k = 0; k < 8; ++k) x[k] = Complex(row[2 * k], row[2 * k + 1]);\n"
               "    S.solutions.push_back(x);\n  }\n  return S;\n}\n\n}  // namespace\n\n"
               "const StartSystem& stored_start_system() {\n  static const StartSystem system = make();\n"
               "  return system;\n}\n\n}  // namespace hexapod::all_solutions\n");
  std::fclose(f);
  std::fprintf(stderr, "wrote %s\n", argv[1]);
  return 0;
}
