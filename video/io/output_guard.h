#pragma once
#include <string>
#include <vector>

namespace bidacl::io {

// The checks a command makes on its output paths before any work starts, so that a run
// never writes into its inputs and never fails after the work for a path it could not
// write. `option` (e.g. "--out") and the paths are named in every message.

// An output directory: not empty, not an input, not inside one and not holding one;
// creatable (its nearest existing ancestor is a writable directory); and, when it
// exists, a directory that is empty unless `overwrite` allows replacing it.
void checkOutputDir(const std::string& option, const std::string& dir, const std::vector<std::string>& inputs,
                    bool overwrite);
// An output file: not empty, not an existing directory, not an input or inside one, and
// in a directory that exists or can be created.
void checkOutputFile(const std::string& option, const std::string& file, const std::vector<std::string>& inputs);

// Throws unless `dir` is missing, or a directory that is empty or may be replaced.
void requireReplaceable(const std::string& dir, bool overwrite);

}  // namespace bidacl::io
