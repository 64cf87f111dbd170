// The material libraries (.mtl) an OBJ output names. The frames keep the input's `mtllib`
// lines as they are, so each library is copied beside the frames once per job: the output
// folder then holds everything its `mtllib` lines name and stays whole when a farm moves or
// shares it (docs/formats.md).
#pragma once

#include "core/diagnostics.h"
#include "job/deform_job.h"
#include "job/plan.h"

namespace fcd {

// Copies each library |plan|'s rest mesh names with a plain `name.mtl` (or `./name.mtl`) from
// the mesh's folder into the output folder, both through fsys/dir.h (no symlink followed,
// the output written atomically). A library already there with the same bytes, or the very
// file (the output folder is the mesh's), is left; one with other bytes is replaced only with
// --overwrite. Anything that cannot be copied (a path into another folder, a missing file, a
// mesh from standard input) is a warning, never an error: the frames are whole without it.
void copyMaterialLibraries(const JobPlan& plan, const DeformOptions& options, Diagnostics& diag);

}  // namespace fcd
