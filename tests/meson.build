# Unit and verification tests. Each test_*.c is one executable; the fast tier
# runs in CI (suite 'fast'); long studies go in suite 'fine'.
unit_tests = [
  'units', 'config', 'distribution', 'packing', 'apollonius', 'circle_area',
  'voxelize', 'micro_h5', 'eos', 'plic', 'riemann', 'sod', 'piston', 'pore_advection', 'pore_collapse', 'noh', 'determinism', 'strength', 'precursor', 'viscous_collapse', 'strength_scenes', 'stability', 'reduce', 'quiescent', 'closure', 'mirror', 'guard', 'subgrid', 'stress', 'run_file', 'plot', 'vmath', 'h5', 'conduction', 'seam',
]
test_exes = {}
png_dep = dependency('libpng')
foreach t : unit_tests
  exe = executable('test_' + t, 'test_' + t + '.c',
    dependencies : t == 'plot' ? [hotspot_dep, png_dep] : hotspot_dep,
    link_language : 'cpp')
  # subgrid: its table entries are small boxes of many short steps, as fast
  # on one thread as on two (11.7 against 12.1 s alone); on two threads
  # beside test_cli.sh's runs the barriers' spin took it from 16 s past its
  # 300 s limit, one thread 15.6 s
  test(t, exe, suite : 'fast', timeout : 300, workdir : meson.current_build_dir(),
    env : t == 'subgrid' ? ['OMP_NUM_THREADS=1'] : [])
  test_exes += {t : exe}
endforeach

# (also suite 'long': the sanitizer tier, .ci/sanitize, leaves it out)
test('cli', find_program('test_cli.sh'),
  args : [hotspot_exe.full_path(), meson.project_source_root()],
  depends : hotspot_exe,
  suite : ['fast', 'long'], timeout : 600, workdir : meson.current_build_dir())

test('reliability', find_program('test_reliability.sh'),
  args : [hotspot_exe.full_path(), meson.project_source_root()],
  depends : hotspot_exe,
  suite : 'fast', timeout : 300, workdir : meson.current_build_dir())

test('checkpoint', find_program('test_checkpoint.sh'),
  args : [hotspot_exe.full_path(), meson.project_source_root()],
  depends : hotspot_exe,
  suite : 'fast', timeout : 600, workdir : meson.current_build_dir())

test('ensemble', find_program('test_ensemble.sh'),
  args : [hotspot_exe.full_path(), meson.project_source_root()],
  depends : hotspot_exe,
  suite : 'fast', timeout : 600, workdir : meson.current_build_dir())

test('study_map', find_program('test_study_map.sh'),
  args : [hotspot_exe.full_path(), meson.project_source_root()],
  depends : hotspot_exe,
  suite : 'fast', timeout : 600, workdir : meson.current_build_dir())

# The fine tier: `meson test -C build --suite fine` (not in CI).
test('noh-fine', test_exes['noh'],
  args : ['fine'], suite : 'fine', timeout : 1200, workdir : meson.current_build_dir())
# plain `meson test` (and .ci/test) runs the fast tier only
add_test_setup('fast', exclude_suites : ['fine'], is_default : true)
