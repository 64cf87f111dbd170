// The small subcommands: validate, info, schema, formats.
#include <iomanip>

#include "anim/animation.h"
#include "anim/motion_warnings.h"
#include "anim/schema.h"
#include "commands.h"
#include "core/diagnostics.h"
#include "core/geometry.h"
#include "description_input.h"
#include "io/mesh_input.h"

#include <memory>

namespace fcd::cli {

void setupValidate(CLI::App& app, Context& ctx) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("validate", "Check an animation description without a mesh");
  cmd->add_option("animation", *path, "Animation description (JSON); - reads stdin")->required();
  cmd->callback([&ctx, path] {
    ctx.action = [&ctx, path] {
      const Animation a = loadDescription(*path, ctx.in);
      Diagnostics diag([&ctx](const std::string& m) { printWarning(ctx, m); });
      warnAboutMotion(a, a.frames.start, a.frames.end, diag);
      const std::vector<const Channel*> channels = a.allChannels();
      size_t keys = 0;
      for (const Channel* c : channels) keys += c->keys.size();
      ctx.out << *path << ": ok: ";
      if (a.version > 1) ctx.out << "version " << a.version << ", ";
      if (a.deformers.size() > 1) ctx.out << a.deformers.size() << " deformers, ";
      ctx.out << channels.size() << " channels, " << keys << " keys, frames " << a.frames.start
              << "-" << a.frames.end;
      if (a.frames.step != 1) ctx.out << "x" << a.frames.step;
      ctx.out << " at " << a.fps << " fps\n";
      return 0;
    };
  });
}

void setupInfo(CLI::App& app, Context& ctx) {
  auto path = std::make_shared<std::string>();
  auto format = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("info", "Print a mesh's counts and bounding box");
  cmd->add_option("mesh", *path, "Mesh file")->required();
  cmd->add_option("--input-format", *format, "Mesh format (default: from its extension)");
  cmd->callback([&ctx, path, format] {
    ctx.action = [&ctx, path, format] {
      Diagnostics diag([&ctx](const std::string& m) { printWarning(ctx, m); });
      const Mesh m = loadMesh(*path, *format, ctx.formats, diag);
      const Box b = boundingBox(m.positions);
      ctx.out << *path << "\n"
              << "  vertices:   " << m.positions.size() << "\n"
              << "  faces:      " << m.faceCount() << "\n"
              << "  corners:    " << m.corners.size() << "\n"
              << "  texcoords:  " << m.texcoords.size() << "\n"
              << "  normals:    " << m.normals.size() << "\n"
              << std::setprecision(9) << "  bbox min:   " << b.min.x << " " << b.min.y << " "
              << b.min.z << "\n"
              << "  bbox max:   " << b.max.x << " " << b.max.y << " " << b.max.z << "\n";
      return 0;
    };
  });
}

void setupSchema(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand("schema", "Print the description's JSON Schema (draft-07)");
  cmd->callback([&ctx] {
    ctx.action = [&ctx] {
      ctx.out << animationSchemaText();
      return 0;
    };
  });
}

namespace {

// A sequence file is read back only by `compare`.
std::string readKind(const FormatDescriptor& f) {
  return f.canRead() ? "yes" : f.read_sequence ? "compare" : "-";
}

std::string writeKind(const FormatDescriptor& f) {
  return f.isChunkable()  ? "sequence (chunkable)"
         : f.isSequence() ? "sequence"
         : f.canWrite()   ? "per frame"
                          : "-";
}

std::string optionUsage(const FormatOption& o) {
  return o.is_switch ? "--" + o.name
                     : "--" + o.name + " " + std::to_string(o.min) + "-" + std::to_string(o.max) +
                           " (default " + std::to_string(o.default_value) + ")";
}

// The table docs/formats.md holds between its formats-table markers (a test compares them).
void printMarkdown(std::ostream& out, const FormatRegistry& formats) {
  out << "| format | extensions | read | write | options |\n|---|---|---|---|---|\n";
  for (const FormatDescriptor& f : formats.all()) {
    std::string exts, opts;
    for (const std::string& e : f.extensions) exts += (exts.empty() ? "" : ", ") + ("`." + e + "`");
    for (const FormatOption& o : f.options)
      opts += (opts.empty() ? "" : "<br>") + ("`" + optionUsage(o) + "`: " + o.help);
    out << "| `" << f.name << "` | " << exts << " | " << readKind(f) << " | " << writeKind(f)
        << " | " << (opts.empty() ? "-" : opts) << " |\n";
  }
}

void printList(std::ostream& out, const FormatRegistry& formats) {
  out << "format  read     write                 options\n";
  for (const FormatDescriptor& f : formats.all()) {
    std::string opts;
    for (const FormatOption& o : f.options) opts += (opts.empty() ? "" : ", ") + optionUsage(o);
    out << std::left << std::setw(8) << f.name << std::setw(9) << readKind(f) << std::setw(22)
        << writeKind(f) << opts << "\n        " << f.summary << "\n";
  }
}

}  // namespace

void setupFormats(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand("formats", "List the mesh formats fcdeform reads and writes");
  auto markdown = std::make_shared<bool>(false);
  cmd->add_flag("--markdown", *markdown, "Print docs/formats.md's table of formats and options");
  cmd->callback([&ctx, markdown] {
    ctx.action = [&ctx, markdown] {
      if (*markdown)
        printMarkdown(ctx.out, ctx.formats);
      else
        printList(ctx.out, ctx.formats);
      return 0;
    };
  });
}

}  // namespace fcd::cli
