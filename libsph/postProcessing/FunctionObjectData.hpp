#pragma once
// Description
//     What a function object wrote: postProcessing/<name>/<startTime>/<name>.dat (or
//     <file>.dat: a free body's record postProcessing/bodies/<startTime>/<body>.dat) of every
//     run (start time) read and joined in time order. Where a restarted run overlaps an
//     earlier one, the later run's samples replace the earlier run's from its start time on.
//     The header comment lines are kept; the last one names the columns ("# Time ...").

#include "case/Case.hpp"
#include "core/Types.hpp"

#include <string>
#include <vector>

namespace sph {

struct FunctionObjectData {
    std::vector<std::string> header;  // comment lines, without the leading '#'
    std::vector<std::string> columns;  // column names, the first being Time
    std::vector<std::vector<Real>> rows;

    //- Index of a column (error naming the file and the columns it has)
    std::size_t column(const std::string& name) const;
    std::vector<Real> values(std::size_t column) const;
    std::string source;  // the folder read, for messages

    //- Read postProcessing/<name>/<startTime>/<file>.dat (file: name by default);
    //  latestRunOnly: only the last start-time folder
    static FunctionObjectData read(const Case& c, const std::string& name, bool latestRunOnly = false,
                                   const std::string& file = "");
};

}  // namespace sph
