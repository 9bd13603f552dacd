#pragma once
// Machine-readable benchmark records for `ctest -L perf` (bench/README.md, "Performance records"):
// one JSON file per benchmark with, per figure, its time, the baseline measured in the same run
// and their ratio, plus the machine and the commit. bench/compare.py prints the change between two.

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hexapod::bench {

struct Record {
  std::string figure;    ///< what was measured
  double value_ns;       ///< its median time per item
  std::string baseline;  ///< what it is compared with, in the same run
  double baseline_ns;
};

/// CPU model name and the vector extensions the kernels may use (from /proc/cpuinfo).
inline std::string machine_name() {
  std::ifstream info("/proc/cpuinfo");
  std::string line, model = "unknown", flags;
  while (std::getline(info, line)) {
    if (model == "unknown" && line.rfind("model name", 0) == 0) model = line.substr(line.find(':') + 2);
    if (flags.empty() && line.rfind("flags", 0) == 0) flags = line;
  }
  std::string isa;
  for (const char* f : {"avx512f", "avx2", "fma"})
    if (flags.find(std::string(" ") + f) != std::string::npos) isa += std::string(isa.empty() ? "" : " ") + f;
  return model + " (" + isa + ")";
}

/// `git rev-parse --short HEAD` in the source tree ("unknown" without git).
inline std::string commit_of(const std::string& source_dir) {
  std::string out;
  if (FILE* pipe = popen(("git -C '" + source_dir + "' rev-parse --short HEAD 2>/dev/null").c_str(), "r")) {
    char buffer[64];
    while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
    pclose(pipe);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

inline std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return q + "\"";
}

/// Writes {"benchmark", "machine", "commit", "records": [{figure, value_ns, baseline, baseline_ns, ratio}]}.
inline bool write_records(const std::string& path, const std::string& benchmark, const std::string& source_dir,
                          const std::vector<Record>& records) {
  std::ostringstream json;
  json.precision(6);
  json << "{\n  \"benchmark\": " << quoted(benchmark) << ",\n  \"machine\": " << quoted(machine_name())
       << ",\n  \"commit\": " << quoted(commit_of(source_dir)) << ",\n  \"records\": [";
  for (std::size_t k = 0; k < records.size(); ++k) {
    const Record& r = records[k];
    json << (k ? "," : "") << "\n    {\"figure\": " << quoted(r.figure) << ", \"value_ns\": " << r.value_ns
         << ", \"baseline\": " << quoted(r.baseline) << ", \"baseline_ns\": " << r.baseline_ns
         << ", \"ratio\": " << r.value_ns / r.baseline_ns << "}";
  }
  json << "\n  ]\n}\n";
  std::ofstream file(path);
  file << json.str();
  return static_cast<bool>(file);
}

}  // namespace hexapod::bench
