// The small subcommands: validate, info, schema, formats.
#include <iomanip>

#include "anim/animation.h"
#include "anim/schema.h"
#include "commands.h"
#include "core/diagnostics.h"
#include "core/geometry.h"
#include "io/mesh_input.h"

namespace fcd::cli {

void setupValidate(CLI::App& app, Context& ctx) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("validate", "Check an animation description without a mesh");
  cmd->add_option("animation", *path, "Animation description (JSON)")->required();
  cmd->callback([&ctx, path] {
    ctx.action = [&ctx, path] {
      const Animation a = loadAnimation(*path);
      size_t keys = 0;
      for (const Channel& c : a.channels) keys += c.keys.size();
      ctx.out << *path << ": ok: " << a.channels.size() << " channels, " << keys << " keys, frames "
              << a.frames.start << "-" << a.frames.end;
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

void setupFormats(CLI::App& app, Context& ctx) {
  CLI::App* cmd = app.add_subcommand("formats", "List the mesh formats fcdeform reads and writes");
  cmd->callback([&ctx] {
    ctx.action = [&ctx] {
      ctx.out << "format  read  write        options\n";
      for (const FormatDescriptor& f : ctx.formats.all()) {
        std::string opts;
        for (const std::string& o : f.options) opts += (opts.empty() ? "" : ", ") + o;
        ctx.out << std::left << std::setw(8) << f.name << std::setw(6)
                << (f.canRead() ? "yes" : "-") << std::setw(13)
                << (f.isSequence() ? "sequence"
                    : f.canWrite() ? "per frame"
                                   : "-")
                << opts << "\n        " << f.summary << "\n";
      }
      return 0;
    };
  });
}

}  // namespace fcd::cli
