# cmake -DNAPPE=<nappe> -DPYTHON=<python3> -DSOURCE=<source> -DBUILD=<build> -DSTUDIES=<dir>
#       -DOUT=<pdf> [-DCOARSE=ALWAYS] [-DFORCE=ON] -P report.cmake
# Renders the report from the studies under STUDIES and the case runs under BUILD/runs-ctest.
# When STUDIES holds no study.json (nothing run yet), or COARSE=ALWAYS, the coarse set
# reports/coarse/*.toml is run first (into BUILD/studies-coarse, or STUDIES with COARSE=ALWAYS)
# and the report is made from it. FORCE=ON reruns the coarse runs even if their inputs are
# unchanged. The manifest goes beside the PDF (<name>.json). The weir's SPH-against-FV pages
# use -DFV_RUN=<folder of a `nappe fv` run>, by default the nightly interFoam run at 1 cm
# (BUILD/runs-ctest/fv_weir_paper) or, without it, the fast pipeline test's tiny run.
foreach(v NAPPE PYTHON SOURCE BUILD STUDIES OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "report.cmake: -D${v}=... is required")
  endif()
endforeach()
file(GLOB_RECURSE have LIST_DIRECTORIES false "${STUDIES}/*/study.json")
set(studies "${STUDIES}")
if(COARSE STREQUAL "ALWAYS" OR NOT have)
  if(NOT COARSE STREQUAL "ALWAYS")
    set(studies "${BUILD}/studies-coarse")
    message(STATUS "no study in ${STUDIES} yet: running the coarse set into ${studies}")
  endif()
  file(GLOB coarse "${SOURCE}/reports/coarse/*.toml")
  set(force)
  if(FORCE)
    set(force --force)
  endif()
  foreach(f ${coarse})
    get_filename_component(stem "${f}" NAME_WE)
    execute_process(COMMAND "${NAPPE}" study "${f}" --out "${studies}/${stem}" --pool "${studies}/pool"
                            --jobs 2 --quiet ${force}
                    RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "nappe study ${f} failed (exit ${rc})")
    endif()
  endforeach()
endif()
# The FV run folders: the first of BUILD/runs-ctest/<candidate> with a summary.json, unless
# given with -D<var>=..., passed to make_report.py as <option>.
set(fv_args)
function(fv_run var option)
  if(NOT DEFINED ${var})
    foreach(candidate ${ARGN})
      if(EXISTS "${BUILD}/runs-ctest/${candidate}/summary.json")
        set(${var} "${BUILD}/runs-ctest/${candidate}")
        break()
      endif()
    endforeach()
  endif()
  if(${var})
    set(fv_args ${fv_args} ${option} "${${var}}" PARENT_SCOPE)
  endif()
endfunction()
fv_run(FV_RUN --fv-run fv_weir_paper fv_weir_pipeline)
# The 10 s comparison (reservoir pressure at 10 s): the nightly interFoam run at 2 cm to 10 s.
fv_run(FV_RUN_LONG --fv-run-long fv_weir_10s)
# The steady weir's FV head: the nightly interFoam run of the rating's middle head or, without
# it, the fast pipeline test's coarse run.
fv_run(FV_STEADY_RUN --fv-steady-run fv_weir_steady_head fv_weir_steady_pipeline)
get_filename_component(out_dir "${OUT}" DIRECTORY)
get_filename_component(out_name "${OUT}" NAME_WE)
execute_process(COMMAND "${PYTHON}" "${SOURCE}/reports/make_report.py" --studies "${studies}"
                        --runs "${BUILD}/runs-ctest" --source "${SOURCE}"
                        --bench "${BUILD}/bench/results.json" --bench "${SOURCE}/bench/results.json"
                        --out "${OUT}" --manifest "${out_dir}/${out_name}.json" ${fv_args}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "make_report.py failed (exit ${rc})")
endif()
