// A plain-text table for terminals and reports: columns padded to their widest cell in code
// points (the reports write … ° θ ζ α), a rule under the header row.
#pragma once

#include <string>
#include <vector>

namespace walk {

// Each row a list of cells, the first row the header; the last column is not padded.
std::string text_table(const std::vector<std::vector<std::string>>& rows);

}  // namespace walk
