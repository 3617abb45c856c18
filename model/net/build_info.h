// The commit of the sources this program was built from ("<sha>-dirty" with local changes,
// "unknown" outside a git checkout). Training stores it in checkpoints to pin resumed runs.
#pragma once

namespace model {

const char* build_commit();

}  // namespace model
