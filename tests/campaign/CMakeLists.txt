# The quick campaigns, as CI runs them: under mpirun -np 2 when the campaign
# runner was built with MPI, then every figure drawn from their JSON.
get_target_property(campaign_definitions aobest-campaign COMPILE_DEFINITIONS)
set(launch "")
if("AOBEST_CAMPAIGN_WITH_MPI" IN_LIST campaign_definitions)
    # --oversubscribe: two ranks even where hwloc sees a single core.
    set(launch ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe)
endif()
# Open MPI refuses root unless told (CI machines run as root), and its
# cross-memory copies fail in containers that forbid ptrace.
set(mpi_environment OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_btl_vader_single_copy_mechanism=none)
set(results "${CMAKE_CURRENT_BINARY_DIR}/results")
file(MAKE_DIRECTORY "${results}")

foreach(figure fig4 fig6 table1 fig2)
    aobest_add_expect_test(campaign.quick_${figure} EXIT 0 MATCH "wrote [^ ]*${figure}\\.json"
        COMMAND ${launch} $<TARGET_FILE:aobest-campaign> ${figure} --quick --out "${results}/${figure}.json")
    set_tests_properties(campaign.quick_${figure} PROPERTIES
        ENVIRONMENT "${mpi_environment}" FIXTURES_SETUP campaign_results)
endforeach()

add_test(NAME campaign.ranks_agree
    COMMAND "${CMAKE_COMMAND}" "-DCAMPAIGN=$<TARGET_FILE:aobest-campaign>" "-DLAUNCH=${launch}"
        "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/ranks" -P "${CMAKE_CURRENT_SOURCE_DIR}/ranks_agree.cmake")
set_tests_properties(campaign.ranks_agree PROPERTIES ENVIRONMENT "${mpi_environment}")

add_test(NAME campaign.resume_agrees
    COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/resume_agrees.sh" $<TARGET_FILE:aobest-campaign>
        "${CMAKE_CURRENT_BINARY_DIR}/resume" "${CMAKE_COMMAND}" "${CMAKE_CURRENT_SOURCE_DIR}/same_results.cmake")

add_test(NAME campaign.refuses_foreign_journal
    COMMAND "${CMAKE_COMMAND}" "-DCAMPAIGN=$<TARGET_FILE:aobest-campaign>"
        "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/foreign" -P "${CMAKE_CURRENT_SOURCE_DIR}/refuses_foreign_journal.cmake")

add_test(NAME campaign.levers_in_json
    COMMAND "${CMAKE_COMMAND}" "-DCAMPAIGN=$<TARGET_FILE:aobest-campaign>"
        "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/levers" -P "${CMAKE_CURRENT_SOURCE_DIR}/levers_in_json.cmake")

add_test(NAME campaign.held_out_in_json
    COMMAND "${CMAKE_COMMAND}" "-DCAMPAIGN=$<TARGET_FILE:aobest-campaign>"
        "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/held-out" -P "${CMAKE_CURRENT_SOURCE_DIR}/held_out_in_json.cmake")

aobest_add_expect_test(campaign.refuses_levers_without_their_lines EXIT nonzero
    MATCH "--shortcut: shortcuts AO-B-EST lines, and campaign fig6 has none"
    COMMAND $<TARGET_FILE:aobest-campaign> fig6 --quick --shortcut 10)

aobest_add_expect_test(campaign.refuses_an_unwritable_out_before_planning EXIT nonzero
    MATCH "--out: cannot write '/nonexistent-aobest-dir/fig6.json'"
    COMMAND $<TARGET_FILE:aobest-campaign> fig6 --quick --out /nonexistent-aobest-dir/fig6.json)
set_tests_properties(campaign.refuses_an_unwritable_out_before_planning PROPERTIES TIMEOUT 20)

# Table I's lines for some of its scenes only: EST and AO-B-EST for each.
aobest_add_expect_test(campaign.table1_scenes EXIT 0 MATCH "table1: 2 line.s. over"
    MATCH_2 "peg-5d +simbody-2 +strict +EST [0-9.]+ .[0-9]+ plans. +AO-B-EST"
    COMMAND $<TARGET_FILE:aobest-campaign> table1 --quick --scenes peg-5d --eval-rollouts 2
        --out "${CMAKE_CURRENT_BINARY_DIR}/table1-scenes.json")
aobest_add_expect_test(campaign.refuses_an_unknown_table1_scene EXIT nonzero
    MATCH "--scenes .peg-5d,peg-3d.: item 2: value 'peg-3d' is not one of peg-5d, rail-3d, puzzle-5d, peg-5d-wide"
    COMMAND $<TARGET_FILE:aobest-campaign> table1 --quick --scenes peg-5d,peg-3d)
aobest_add_expect_test(campaign.refuses_scenes_outside_table1 EXIT nonzero
    MATCH "--scenes: chooses Table I's lines; campaign fig6 has its own"
    COMMAND $<TARGET_FILE:aobest-campaign> fig6 --quick --scenes peg-5d)

aobest_add_expect_test(campaign.refuses_unknown_campaign EXIT nonzero
    MATCH "CAMPAIGN: value 'fig9' is not one of fig4, fig5, fig6, table1, fig2"
    COMMAND $<TARGET_FILE:aobest-campaign> fig9 --quick)

# Stored plans rolled out again: the file's own evaluation gives its counts.
if(TARGET aobest-rollout)
    aobest_add_expect_test(campaign.rollout_reproduces_stored EXIT 0
        MATCH "as stored: every plan gives the stored counts"
        COMMAND $<TARGET_FILE:aobest-rollout> "${results}/table1.json" --line rail-3d/est --evaluation simbody-5)
    aobest_add_expect_test(campaign.rollout_refuses_an_unknown_line EXIT nonzero
        MATCH "--line: value 'peg-9d/est' is not a line of"
        COMMAND $<TARGET_FILE:aobest-rollout> "${results}/table1.json" --line peg-9d/est)
    # Judged later: the plans held 0.5 s more, so no longer "as stored"; a hold off the step is refused.
    aobest_add_expect_test(campaign.rollout_with_a_hold EXIT 0
        MATCH "rail-3d/est on simbody, held 0.5 s after the plan, [0-9]+ plans, [0-9]+ rollouts"
        COMMAND $<TARGET_FILE:aobest-rollout> "${results}/table1.json" --line rail-3d/est --evaluation simbody-5
            --hold 0.5)
    aobest_add_expect_test(campaign.rollout_refuses_a_hold_off_the_step EXIT nonzero
        MATCH "--hold: value 5e-04 must be a whole multiple of the rail-3d scene's time step 0.001 s"
        COMMAND $<TARGET_FILE:aobest-rollout> "${results}/table1.json" --line rail-3d/est --evaluation simbody-5
            --hold 0.0005)
    set_tests_properties(campaign.rollout_reproduces_stored campaign.rollout_refuses_an_unknown_line
        campaign.rollout_with_a_hold campaign.rollout_refuses_a_hold_off_the_step PROPERTIES
        FIXTURES_REQUIRED campaign_results)
endif()

# The plots need Debian's python3 with python3-matplotlib.
find_program(AOBEST_PLOT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(AOBEST_PLOT_PYTHON)
    execute_process(COMMAND "${AOBEST_PLOT_PYTHON}" -c "import matplotlib" RESULT_VARIABLE no_matplotlib
        OUTPUT_QUIET ERROR_QUIET)
endif()
if(AOBEST_PLOT_PYTHON AND no_matplotlib EQUAL 0)
    add_test(NAME campaign.plots
        COMMAND "${CMAKE_COMMAND}" "-DPYTHON=${AOBEST_PLOT_PYTHON}"
            "-DPLOT=${PROJECT_SOURCE_DIR}/examples/plots/plot_campaign.py"
            "-DSCENES=${PROJECT_SOURCE_DIR}/examples/scenes" "-DRESULTS=${results}"
            "-DWORK_DIR=${results}/figures" -P "${CMAKE_CURRENT_SOURCE_DIR}/plots_reproducible.cmake")
    set_tests_properties(campaign.plots PROPERTIES FIXTURES_REQUIRED campaign_results)
else()
    message(STATUS "aobest: no campaign.plots test (needs python3-matplotlib)")
endif()
