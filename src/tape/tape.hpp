// The tape module in one include: tape files (tape_file.hpp), a job's tape directory with
// atomic commit (tape_directory.hpp) and the dumps (dump.hpp).
#pragma once

#include "tape/dump.hpp"
#include "tape/tape_directory.hpp"
#include "tape/tape_file.hpp"
