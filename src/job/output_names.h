// Output file names from a pattern: {stem}, {frame}, {frame:0N} and {ext}. In a job with any
// subframe every frame is named with three decimals ({frame:04} gives 0001.250, 0002.000), so
// names sort and never depend on which frames a chunk has. The pattern is
// expanded here, never passed to printf, and the result must be a plain file name inside the
// output folder (no '/', no "..", no NUL).
#pragma once

#include <string>

namespace fcd {

// Throws fcd::Error (Usage) for an unknown field or a name that would leave the folder.
void checkNamePattern(const std::string& pattern);
// |decimals|: the job has a subframe (anySubframe of all its frames).
std::string expandNamePattern(const std::string& pattern, const std::string& stem, double frame,
                              const std::string& ext, bool decimals = false);

// Whether |pattern| puts the frame number in the name.
bool patternNamesFrame(const std::string& pattern);

// Throws fcd::Error (Usage) when |name| (from |pattern|) is one that fcdeform keeps for its
// own files: a manifest (*.manifest.json), a journal (*.journal), a shared file being filled
// (*.partial) or a temporary (*.tmp-*).
void checkNotReserved(const std::string& name, const std::string& pattern);

// The default pattern: "{stem}.{frame:04}.{ext}" per frame, "{stem}.{ext}" for a sequence file.
std::string defaultNamePattern(bool sequence);

}  // namespace fcd
