project('hotspot', ['c', 'cpp'],
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0',
  default_options : [
    'c_std=c11', 'cpp_std=c++17', 'warning_level=2', 'werror=true',
    'buildtype=release', 'b_ndebug=if-release',
  ])

cc = meson.get_compiler('c')
cxx = meson.get_compiler('cpp')

# -std=c11 hides POSIX and M_PI; ask for them explicitly.
add_project_arguments('-D_POSIX_C_SOURCE=200809L', '-D_DEFAULT_SOURCE', language : 'c')
# Messages are cut to their buffers on purpose.
add_project_arguments('-Wno-format-truncation', language : ['c', 'cpp'])
# Floating point as written: no fused multiply-add contraction (every
# verification figure was measured without it), no errno from sqrt and the
# like (it puts a branch into every loop that takes a root, which stops the
# loop from vectorising; nothing here reads errno after a math call), and no
# floating-point traps (nothing here enables them), so that a division
# under a condition may be computed in every lane of a vector and the
# unwanted lanes dropped. None of the three changes a result: nothing is
# reassociated or contracted.
add_project_arguments('-ffp-contract=off', '-fno-math-errno', '-fno-trapping-math',
                      language : ['c', 'cpp'])
# The instruction set (meson_options.txt): vectorised loops give the same
# results at every level, since without -ffast-math nothing is reassociated.
isa = get_option('isa')
isa_args = []
if isa == 'native'
  isa_args = ['-march=native']
elif isa != 'baseline' and host_machine.cpu_family() == 'x86_64'
  isa_args = ['-march=' + isa, '-mtune=generic']
endif
foreach a : isa_args
  if not cc.has_argument(a)
    error('the compiler does not take ' + a + ': configure with -Disa=baseline')
  endif
endforeach
add_project_arguments(isa_args, language : ['c', 'cpp'])
# Below x86-64-v3, vmath.h's 4-lane vectors are wider than a register and
# GCC warns, wherever one of its functions is inlined, that passing one
# would change the ABI; they are always inline, and no vector is passed.
if isa_args.length() == 0 or isa == 'x86-64-v2'
  add_project_arguments('-Wno-psabi', language : ['c', 'cpp'])
endif
add_project_link_arguments(isa_args, language : ['c', 'cpp'])
add_project_arguments('-DHOTSPOT_ISA="' + (isa_args.length() > 0 ? isa : 'baseline') + '"',
                      language : ['c', 'cpp'])

# The AVX-512 copies of some row kernels (include/hotspot/wide.h), chosen at
# run time where the CPU has it; x86-64 only.
if get_option('avx512') and host_machine.cpu_family() == 'x86_64'
  add_project_arguments('-DHOTSPOT_AVX512', language : ['c', 'cpp'])
endif

if get_option('sanitize')
  san_args = ['-fsanitize=address,undefined', '-fno-sanitize-recover=undefined',
              '-fno-omit-frame-pointer']
  add_project_arguments(san_args, language : 'c')
  add_project_link_arguments(san_args, language : ['c', 'cpp'])
endif

m_dep = cc.find_library('m')
gsl_dep = dependency('gsl')
hdf5_dep = dependency('hdf5', language : 'c')
hdf5_hl_dep = cc.find_library('hdf5_hl',
  dirs : ['/usr/lib/x86_64-linux-gnu/hdf5/serial', '/usr/lib/aarch64-linux-gnu/hdf5/serial'])
inih_dep = dependency('inih')
plplot_dep = dependency('plplot')
cjson_dep = dependency('libcjson')
omp_dep = dependency('openmp')
zlib_dep = dependency('zlib') # the snapshot's chunks compressed on every thread (src/io/h5.c)
# Ensembles over MPI ranks (DESIGN §14): only the ensemble command uses it.
mpi_dep = dependency('mpi', language : 'c')

# CGAL 5 is header-only; its exact kernels need gmp and mpfr.
cgal_deps = [cxx.find_library('gmp'), cxx.find_library('mpfr')]
if not cxx.has_header('CGAL/Apollonius_graph_2.h')
  error('CGAL headers not found: install libcgal-dev (.ci/install-deps)')
endif
# Debian 12's OpenVDB ships no pkg-config file.
openvdb_deps = [cxx.find_library('openvdb'), dependency('tbb'), dependency('Imath')]

inc = include_directories('include')
datadir = meson.current_source_dir()
add_project_arguments('-DHOTSPOT_DATADIR="' + datadir + '"',
                      '-DHOTSPOT_VERSION="' + meson.project_version() + '"',
                      language : ['c', 'cpp'])

core_src = files(
  'src/core/error.c',
  'src/core/units.c',
  'src/core/keys.c',
  'src/core/config.c',
  'src/core/rng.c',
  'src/core/mesh.c',
  'src/core/textfile.c',
  'src/core/gsl_errors.c',
  'src/core/wide.c',
)
micro_src = files(
  'src/micro/distribution.c',
  'src/micro/distribution_file.c',
  'src/micro/spatial_hash.c',
  'src/micro/packing.c',
  'src/micro/pore_list.c',
  'src/micro/pack_check.c',
  'src/micro/pack_stats.c',
  'src/micro/circle_area.c',
  'src/micro/voxelize.c',
  'src/micro/microstructure.c',
)
adapter_src = files(
  'src/adapters/apollonius.cpp',
  'src/adapters/levelset.cpp',
)
physics_src = files(
  'src/physics/eos.c',
  'src/physics/riemann_exact.c',
  'src/physics/sgl_law.c',
  'src/physics/strength.c',
  'src/physics/strength_wide.c',
)
solver_src = files(
  'src/solver/fields.c',
  'src/solver/init.c',
  'src/solver/quiescent.c',
  'src/solver/boundary.c',
  'src/solver/thermo.c',
  'src/solver/viscosity.c',
  'src/solver/timestep.c',
  'src/solver/pdv.c',
  'src/solver/stress.c',
  'src/solver/conduction.c',
  'src/solver/accelerate.c',
  'src/solver/flux.c',
  'src/solver/tallies.c',
  'src/solver/plic.c',
  'src/solver/remap_cells.c',
  'src/solver/remap_momentum.c',
  'src/solver/remap_return.c',
  'src/solver/remap.c',
  'src/solver/guard.c',
  'src/solver/diagnostics.c',
  'src/solver/hydro.c',
  'src/solver/state.c',
)
io_src = files(
  'src/io/h5.c',
  'src/io/micro_h5.c',
  'src/io/xdmf.c',
  'src/io/csv.c',
  'src/io/plot.c',
  'src/io/outputs.c',
  'src/io/run_h5.c',
  'src/io/run_read.c',
  'src/io/subgrid_h5.c',
  'src/io/checkpoint_h5.c',
)
run_src = files(
  'src/run/simulate.c',
  'src/run/memory.c',
)
study_src = files(
  'src/study/collapse.c',
  'src/study/map.c',
  'src/study/scene.c',
  'src/study/subgrid.c',
)
ensemble_src = files(
  'src/ensemble/plan.c',
  'src/ensemble/member.c',
  'src/ensemble/aggregate.c',
  'src/ensemble/slurm.c',
  'src/ensemble/figures.c',
  'src/ensemble/map.c',
)
reduce_src = files(
  'src/reduce/histogram.c',
  'src/reduce/bulk.c',
  'src/reduce/hotspots.c',
  'src/reduce/report.c',
  'src/reduce/reduce_run.c',
  'src/reduce/compare.c',
  'src/reduce/subgrid.c',
)

adapters_lib = static_library('hotspot_adapters', adapter_src,
  include_directories : inc,
  dependencies : cgal_deps + openvdb_deps,
  cpp_args : ['-Wno-deprecated-declarations'])

deps = [m_dep, gsl_dep, hdf5_dep, hdf5_hl_dep, inih_dep, plplot_dep, cjson_dep, omp_dep, zlib_dep]

# The hot loops call the EOS and strength models across files: link-time
# optimization inlines them (the C++ adapters stay out of it).
lto_args = ['-flto=auto', '-ffat-lto-objects']

hotspot_lib = static_library('hotspot', core_src + micro_src + physics_src + solver_src + io_src + run_src + study_src + reduce_src + ensemble_src,
  include_directories : inc,
  dependencies : deps,
  c_args : lto_args,
  link_with : adapters_lib)

hotspot_dep = declare_dependency(
  include_directories : inc,
  link_with : [hotspot_lib, adapters_lib],
  link_args : lto_args,
  dependencies : deps + cgal_deps + openvdb_deps)

cli_src = files(
  'src/cli/main.c',
  'src/cli/cmd_sample.c',
  'src/cli/cmd_pack.c',
  'src/cli/cmd_slab.c',
  'src/cli/cmd_bench.c',
  'src/cli/cmd_study.c',
  'src/cli/study_collapse.c',
  'src/cli/study_convergence.c',
  'src/cli/study_stability.c',
  'src/cli/study_subgrid.c',
  'src/cli/progress.c',
  'src/cli/study_map.c',
  'src/cli/cmd_reduce.c',
  'src/cli/cmd_run.c',
  'src/cli/cmd_ensemble.c',
  'src/cli/options.c',
)
# hotspot --version: the source revision (git describe at build time)
revision_h = vcs_tag(command : ['git', '-C', meson.current_source_dir(), 'describe', '--always',
                                '--dirty', '--abbrev=12'],
                     input : 'src/cli/revision.h.in', output : 'revision.h',
                     fallback : 'unknown: not built from git')
hotspot_exe = executable('hotspot', cli_src + [revision_h],
  c_args : ['-DHOTSPOT_INIH_VERSION="' + inih_dep.version() + '"'],
  dependencies : [hotspot_dep, mpi_dep],
  link_language : 'cpp',
  install : true)

subdir('tests')
