// fcdeform compare A B [--tolerance X] [--relative] [--json]
#include <cstdio>

#include "commands.h"
#include "compare/compare.h"
#include "core/diagnostics.h"

namespace fcd::cli {

namespace {

struct CompareArgs {
  std::string a, b;
  CompareOptions options;
  bool json = false;
};

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void printText(std::ostream& out, const CompareReport& r) {
  for (const FrameComparison& f : r.frames) {
    out << f.label << ": max deviation " << number(f.max_deviation) << " at vertex "
        << f.worst_vertex;
    if (f.over) out << "; " << f.over << " vertices over " << number(f.tolerance);
    for (const std::string& t : f.topology) out << "; topology: " << t;
    out << "\n";
  }
  for (const std::string& m : r.missing) out << "missing: " << m << "\n";
  if (const FrameComparison* f = r.firstOver())
    out << "first over tolerance: " << f->label << ", vertex " << f->first_over << "\n";
  out << (r.within() ? "within tolerance" : "DIFFERENT") << " (" << r.kind << ", "
      << r.frames.size() << " frame" << (r.frames.size() == 1 ? "" : "s") << " compared)\n";
}

void printJson(std::ostream& out, const CompareReport& r) {
  out << "{\"kind\":" << jsonQuote(r.kind) << ",\"within\":" << (r.within() ? "true" : "false")
      << ",\"frames\":[";
  for (size_t i = 0; i < r.frames.size(); ++i) {
    const FrameComparison& f = r.frames[i];
    out << (i ? "," : "") << "{\"label\":" << jsonQuote(f.label) << ",\"vertices\":" << f.vertices
        << ",\"max_deviation\":" << number(f.max_deviation)
        << ",\"worst_vertex\":" << f.worst_vertex << ",\"tolerance\":" << number(f.tolerance)
        << ",\"over\":" << f.over;
    if (f.over) out << ",\"first_over\":" << f.first_over;
    out << ",\"topology\":[";
    for (size_t k = 0; k < f.topology.size(); ++k)
      out << (k ? "," : "") << jsonQuote(f.topology[k]);
    out << "]}";
  }
  out << "],\"missing\":[";
  for (size_t k = 0; k < r.missing.size(); ++k) out << (k ? "," : "") << jsonQuote(r.missing[k]);
  out << "]";
  if (const FrameComparison* f = r.firstOver())
    out << ",\"first_over\":{\"label\":" << jsonQuote(f->label) << ",\"vertex\":" << f->first_over
        << "}";
  out << "}\n";
}

}  // namespace

void setupCompare(CLI::App& app, Context& ctx) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare",
                                     "Compare two meshes, folders of frames, manifests or point "
                                     "caches (exit 0 same, 1 different)");
  cmd->add_option("a", args->a, "Reference (e.g. the golden copy)")->required();
  cmd->add_option("b", args->b, "Candidate")->required();
  cmd->add_option("--tolerance", args->options.tolerance,
                  "Largest allowed distance between corresponding vertices (default 0)");
  cmd->add_flag("--relative", args->options.relative,
                "Read --tolerance as a fraction of A's bounding-box diagonal");
  cmd->add_option("--input-format", args->options.input_format, "Mesh format of A and B");
  cmd->add_flag("--json", args->json, "Print the report as JSON");
  cmd->callback([&ctx, args] {
    ctx.action = [&ctx, args] {
      Diagnostics diag([&ctx](const std::string& m) { printWarning(ctx, m); });
      const CompareReport r = compareInputs(args->a, args->b, args->options, ctx.formats, diag);
      // -q: nothing but errors; the exit code is the answer.
      if (!ctx.quiet && args->json) printJson(ctx.out, r);
      if (!ctx.quiet && !args->json) printText(ctx.out, r);
      return r.within() ? 0 : 1;
    };
  });
}

}  // namespace fcd::cli
