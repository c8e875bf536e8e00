# The command line (examples/tempo/): each subcommand on the built-in task, and bad input
# with the exit status and message a user sees.
function(tempo_cli_test name exit match)
    add_test(NAME cli/${name}
        COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:tempo_cli>;${ARGN}" -DEXIT=${exit}
                "-DMATCH=${match}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
endfunction()
tempo_cli_test(plan 0 "Plan \\(seconds" plan --synthetic 20 --svg ${CMAKE_CURRENT_BINARY_DIR}/cli-plan.svg
               --json ${CMAKE_CURRENT_BINARY_DIR}/cli-plan.json)
tempo_cli_test(assignments 0 "#2  score" assignments --synthetic 20 --top 2)
tempo_cli_test(assignments_json 0 "wrote .*cli-assignments.json" assignments --synthetic 20 --top 2
               --json ${CMAKE_CURRENT_BINARY_DIR}/cli-assignments.json)
tempo_cli_test(paper_method 0 "Plan \\(seconds" plan --synthetic 20 --score paper --objective pair_models)
tempo_cli_test(unknown_score 2 "--score: bogus not in" plan --score bogus)
tempo_cli_test(evaluate 0 "plan closer than the most characteristic demonstration" evaluate --synthetic 10
               --repetitions 2)
tempo_cli_test(evaluate_subtasks 0 "Subtask 0 \\(5 actions\\): plan closer.*by the per-endpoint RMS distance"
               evaluate --synthetic 10 --repetitions 2)
tempo_cli_test(plan_subtasks 0 "3 subtask\\(s\\) from chains of meets.*left: hold bowl spans subtasks 0, 1"
               plan --synthetic 20)
tempo_cli_test(inspect 0 "Pre-assigned pairs: " inspect --synthetic 20)
tempo_cli_test(inspect_pair 0 "observed together in 20 demonstrations" inspect --synthetic 20 --pair 0 1)
tempo_cli_test(inspect_bad_pair 2 "--pair 3 3: give two different actions below" inspect --synthetic 20 --pair 3 3)
tempo_cli_test(modes 0 "Mode 0: 20 demonstrations \\(100 %\\)" modes --synthetic 20)
tempo_cli_test(plan_realism 0 "Realism: [0-9]+ of 12 durations inside their demonstrated p10–p90; length" plan --synthetic 20)
tempo_cli_test(bad_duration_share 2 "--duration-share" plan --duration-share -1)
tempo_cli_test(bad_node_limit 2 "--node-limit" plan --node-limit 0)
tempo_cli_test(node_limit_stops_the_search 1 "no consistent assignment found \\(node limit after 2 nodes\\).*raise pipeline_options.search.node_limit \\(tempo --node-limit\\)" plan --synthetic 20 --node-limit 1)
tempo_cli_test(plan_left_out 0 "Left out: 0 of 240 labelled segments" plan --synthetic 20)
tempo_cli_test(modes_json 0 "wrote .*cli-modes.json" modes --synthetic 20
               --json ${CMAKE_CURRENT_BINARY_DIR}/cli-modes.json)
tempo_cli_test(modes_either_hand 0 "Mode 1: [0-9]+ demonstrations" modes --builtin either_hand)
tempo_cli_test(plan_mode 0 "mode 0 \\(20 of 20 demonstrations\\)" plan --synthetic 20
               --json ${CMAKE_CURRENT_BINARY_DIR}/cli-plan-mode.json)
tempo_cli_test(plan_mode_all 0 "Task \"prepare cereals\": 12 actions" plan --synthetic 20 --mode all)
tempo_cli_test(plan_either_hand_mode 0 "mode 1 \\([0-9]+ of 60 demonstrations\\)" plan
               --builtin either_hand --mode 1)
tempo_cli_test(identity_occurrence 0 "Plan \\(seconds" plan --synthetic 20 --identity occurrence)
tempo_cli_test(unknown_identity 2 "--identity: bogus not in" plan --identity bogus)
tempo_cli_test(mode_out_of_range 2 "mode 1 does not exist: task \"prepare cereals\" has 1 mode" plan --synthetic 20 --mode 1)
tempo_cli_test(mode_not_a_number 2 "--mode first: give a mode number" plan --synthetic 20 --mode first)
tempo_cli_test(help 0 "assignments" --help)
tempo_cli_test(missing_file 2 "tempo: /nonexistent/demonstrations.json: the file does not exist"
               plan /nonexistent/demonstrations.json)
tempo_cli_test(malformed_json 2 "malformed.json: invalid JSON at byte"
               plan ${CMAKE_CURRENT_SOURCE_DIR}/malformed.json)
tempo_cli_test(unknown_task 2 "--task: Value 42 not in range 1 to 9" plan --bimacs /nonexistent --task 42)
tempo_cli_test(negative_count 2 "--synthetic: Value -5 not in range 1 to 100000" plan --synthetic -5)
tempo_cli_test(negative_top 2 "--top: Value -1 not in range" assignments --top -1)
tempo_cli_test(evaluate_too_few 2 "tempo evaluate: the learning curve needs at least 3 demonstrations to learn from, and the chosen mode has 2"
               evaluate --synthetic 2)
tempo_cli_test(duplicate_member 2 "duplicate_member.json: /task: this member is given twice"
               plan ${CMAKE_CURRENT_SOURCE_DIR}/duplicate_member.json)
tempo_cli_test(unknown_option 2 "--bogus" plan --bogus)
tempo_cli_test(unknown_subcommand 2 "tempo: unknown subcommand \"frobnicate\" \\(expected one of: plan assignments evaluate inspect modes consistency closure\\)" frobnicate)
tempo_cli_test(time_limit_nan 2 "--time-limit: Value nan is not a finite number at least 0" plan --time-limit nan)
tempo_cli_test(time_limit_inf 2 "--time-limit: Value inf is not a finite number at least 0" plan --time-limit inf)
tempo_cli_test(time_limit_negative 2 "--time-limit: Value -1 is not a finite number at least 0" plan --time-limit -1)
tempo_cli_test(repetitions_zero 2 "--repetitions: Value 0 not in range 1 to 100000" evaluate --repetitions 0)
tempo_cli_test(output_is_input 2 "--json .*duplicate_member.json is the input file: writing it would replace the demonstrations"
               plan ${CMAKE_CURRENT_SOURCE_DIR}/duplicate_member.json --json ${CMAKE_CURRENT_SOURCE_DIR}/duplicate_member.json)
tempo_cli_test(outputs_collide 2 "--json and --svg name one file, .*cli-collide.out: one output would replace the other"
               plan --synthetic 5 --json ${CMAKE_CURRENT_BINARY_DIR}/cli-collide.out --svg ${CMAKE_CURRENT_BINARY_DIR}/cli-collide.out)
tempo_cli_test(no_subcommand 2 "subcommand" )
tempo_cli_test(consistency 0 "chain: consistent \\(3 variables.*cycle: inconsistent"
               consistency ${CMAKE_CURRENT_SOURCE_DIR}/networks.csp)
tempo_cli_test(consistency_scenario 0 "chain, a scenario\n0 1 \\( < \\)\n0 2 \\( < \\)\n1 2 \\( < \\)\n\\."
               consistency ${CMAKE_CURRENT_SOURCE_DIR}/networks.csp --scenario --split basic)
tempo_cli_test(closure 0 "2 #chain\n0 1 \\( < m \\)\n0 2 \\( < \\)\n1 2 \\( < \\)\n\\..*cycle: inconsistent"
               closure ${CMAKE_CURRENT_SOURCE_DIR}/networks.csp)
tempo_cli_test(bad_network 2 "bad_network.csp:3: unknown relation \"before\" \\(expected < m o fi di si = s d f oi mi >\\)"
               consistency ${CMAKE_CURRENT_SOURCE_DIR}/bad_network.csp)
tempo_cli_test(closure_output_is_input 2 "--output .*networks.csp is the input file"
               closure ${CMAKE_CURRENT_SOURCE_DIR}/networks.csp --output ${CMAKE_CURRENT_SOURCE_DIR}/networks.csp)
tempo_cli_test(closure_output 0 "cycle: inconsistent.*wrote .*cli-closure.csp"
               closure ${CMAKE_CURRENT_SOURCE_DIR}/networks.csp --output ${CMAKE_CURRENT_BINARY_DIR}/cli-closure.csp)
