// Everything the listing prints, in one include for the job runner: the report's
// tables (tables.hpp), the segment summaries and IFOUT output (segment_blocks.hpp),
// and the banner, card echo, error block and dayfile (job_blocks.hpp).
#pragma once

#include "listing/job_blocks.hpp"
#include "listing/printer.hpp"
#include "listing/segment_blocks.hpp"
#include "listing/tables.hpp"
