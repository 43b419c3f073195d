#include <iostream>

#include "app/build_info.hpp"
#include "app/commands.hpp"
#ifdef DEMCAL_WITH_MPI
#include "app/mpi_run.hpp"
#endif
#include "app/simd_level.hpp"
#include "kernel/common/input_error.hpp"

namespace demcal::app {

int version(const Args& args) {
  if (!args.empty()) throw InputError("usage: demcal --version");
  std::cout << "demcal " << build::version() << '\n'
            << "commit " << build::commit() << '\n'
            << "build " << build::build_type() << ", " << build::compiler() << '\n'
            << "contact laws " << simd_level() << ", picked at load time\n"
            << "results key " << build::results_key() << " (" << build::results_key_files()
            << " source files, the compiler and its flags)\n"
            << "flags " << build::flags() << '\n'
#ifdef DEMCAL_WITH_MPI
            << "mpi " << mpi_library() << " (mpirun -np N demcal run STUDY.json: docs/cluster.md)\n";
#else
            << "mpi not built (one machine only: docs/cluster.md)\n";
#endif
  return 0;
}

}  // namespace demcal::app
