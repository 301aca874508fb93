# catapult.tcl - Catapult HLS (10.x Tcl syntax) script for the C++ allocator top
# tva::hls::pso_mpc_top (hls/alloc/pso_mpc.hpp): clock, pipelining, unrolling and memory mapping
# that the hand-written RTL (rtl/) implements, loop by loop, each directive next to the RTL module
# and pipeline stage that realises it (hls/alloc/cycle_model.hpp states the schedule exactly).
#
# Run (from anywhere; the Catapult project is created in the work folder):
#   catapult -shell -file hls/directives/catapult.tcl
# Settings: as key=value words in Catapult's argv, or environment variables, or the defaults:
#   root=DIR        TVA_REPO_ROOT          repository root (default: two folders above this file)
#   gen=DIR         TVA_GEN_DIR            generated folder with tva_target.tcl
#                                          (default: <root>/build/rtl/generated, written by cmake)
#   work=DIR        TVA_CATAPULT_WORK      project folder (default: <root>/build/catapult)
#   types=ac|tva    TVA_CATAPULT_TYPES     ac: Catapult's ac_types (default), tva: hls/types
#   ac_dir=DIR      TVA_AC_TYPES_DIR       ac_int.h / ac_fixed.h (default $MGC_HOME/shared/include)
#   eigen=DIR       TVA_EIGEN_DIR          Eigen headers (default /usr/include/eigen3)
#   std=c++NN       TVA_CATAPULT_CXX_STD   C++ standard (default: c++17 for ac, c++20 for tva)
#   techlib=SPEC    TVA_CATAPULT_TECHLIB   base library, `name -- options` as for
#                                          `solution library add` (default: looked up in
#                                          Catapult's library tree by ::tva(device))
#   ram_libs=LIST   TVA_CATAPULT_RAM_LIBS  memory libraries to add (default: those the lookup
#                                          lists after the base library)
#   ram_module=M    TVA_CATAPULT_RAM       LIB.MODULE for the particle memories: one write port,
#                                          one registered read port, read-before-write (as
#                                          rtl/swarm/tva_ram_1w1r.sv); `auto` leaves the choice to
#                                          Catapult. No default: the Catapult name of a Stratix
#                                          III M9K module could not be checked here.
#   stop=STAGE      TVA_CATAPULT_STOP      compile | assembly | architect | extract (default)
#   help=1                                 print this and stop
# Every number comes from the generated tva_target.tcl (::tva(...), rtl/gen from
# hls/alloc/target.hpp, cycle_model.hpp and, for the memories' word lengths, config.hpp);
# nothing of them is typed here. The check tests/hls_directives runs this
# script in tclsh against stub Catapult commands (README.md there).
#
# Loop and memory names. Catapult names a loop by its C++ label, nested under its parents
# (/<design>/core/main/ITERATIONS/PARTICLES); a loop of an inlined function may carry the
# function as a prefix (<function>:LABEL) and a repeated one a suffix (LABEL#1). The directives
# below therefore name labels only; tva_cat_find_loops resolves each label to every loop of that
# name in the compiled design and stops with an error if there is none. Struct members keep their
# path (state.x_:rsc); tva_cat_find_resources does the same for them.

# ================================================================== settings
proc tva_cat_usage {} {
  set f [open [info script] r]
  set lines [split [read $f] \n]
  close $f
  foreach l $lines {
    if {![string match "#*" $l]} break
    puts [string range $l 2 end]
  }
}

proc tva_cat_fail {msg} {
  puts stderr "catapult.tcl: ERROR: $msg"
  error "catapult.tcl: $msg"
}

set tva_cat_dir [file dirname [file normalize [info script]]]
array unset tva_opt
array set tva_opt [list \
  root [file dirname [file dirname $tva_cat_dir]] gen {} work {} types ac ac_dir {} eigen {} \
  std {} techlib {} ram_libs {} ram_module {} stop extract help 0]
foreach {key var} {root TVA_REPO_ROOT gen TVA_GEN_DIR work TVA_CATAPULT_WORK
                   types TVA_CATAPULT_TYPES ac_dir TVA_AC_TYPES_DIR eigen TVA_EIGEN_DIR
                   std TVA_CATAPULT_CXX_STD techlib TVA_CATAPULT_TECHLIB
                   ram_libs TVA_CATAPULT_RAM_LIBS ram_module TVA_CATAPULT_RAM
                   stop TVA_CATAPULT_STOP} {
  if {[info exists ::env($var)] && $::env($var) ne {}} {set tva_opt($key) $::env($var)}
}
# Catapult passes its own options in ::argv too; only key=value words are ours.
if {[info exists ::argv]} {
  foreach word $::argv {
    if {$word in {help -help --help -h}} {set tva_opt(help) 1; continue}
    if {![regexp {^([a-z_]+)=(.*)$} $word -> key value]} continue
    if {![info exists tva_opt($key)]} {
      tva_cat_fail "unknown setting '$key' (known: [lsort [array names tva_opt]]; help=1 lists them)"
    }
    set tva_opt($key) $value
  }
}
if {$tva_opt(help)} {
  tva_cat_usage
  return
}
set tva_opt(root) [file normalize $tva_opt(root)]
if {$tva_opt(gen) eq {}} {set tva_opt(gen) [file join $tva_opt(root) build rtl generated]}
if {$tva_opt(work) eq {}} {set tva_opt(work) [file join $tva_opt(root) build catapult]}
set tva_opt(gen) [file normalize $tva_opt(gen)]
if {$tva_opt(ac_dir) eq {} && [info exists ::env(MGC_HOME)]} {
  set tva_opt(ac_dir) [file join $::env(MGC_HOME) shared include]
}
if {$tva_opt(stop) ni {compile assembly architect extract}} {
  tva_cat_fail "stop=$tva_opt(stop): expected compile, assembly, architect or extract"
}

if {$tva_opt(ram_module) eq {} && $tva_opt(stop) ni {compile assembly}} {
  tva_cat_fail "ram_module= (TVA_CATAPULT_RAM) is not set: give the LIB.MODULE, from the memory libraries loaded (ram_libs=), with one write port and one registered read port, read-before-write, as rtl/swarm/tva_ram_1w1r.sv (e.g. Altera_M20K.M20K_1R1W_RBW on Arria 10), or auto"
}

# ================================================================== target and design
set tva_target_file [file join $tva_opt(gen) tva_target.tcl]
if {![file isfile $tva_target_file]} {
  tva_cat_fail "$tva_target_file not found: configure the build first (cmake -S . -B build; rtl/gen writes it into build/rtl/generated), or set gen=DIR / TVA_GEN_DIR"
}
source $tva_target_file
foreach key {clock_period_ns clock_hz family device particles iterations dims eval_interval
             eval_latency setup_cycles iteration_cycles solve_cycles} {
  if {![info exists ::tva($key)]} {tva_cat_fail "$tva_target_file does not set ::tva($key)"}
}
# The schedule the directives below state (cycle_model.hpp iteration_cycles()): P particles one
# every eval_interval clocks into the evaluator, the iterations back to back.
if {$::tva(iteration_cycles) != $::tva(particles) * $::tva(eval_interval)} {
  tva_cat_fail "::tva(iteration_cycles) = $::tva(iteration_cycles) is not particles x eval_interval: the generated file and these directives disagree"
}
if {abs(1e9 / $::tva(clock_hz) - $::tva(clock_period_ns)) > 1e-6 * $::tva(clock_period_ns)} {
  tva_cat_fail "::tva(clock_period_ns) $::tva(clock_period_ns) does not match ::tva(clock_hz) $::tva(clock_hz)"
}

source [file join $tva_cat_dir design.tcl]
if {$tva_opt(types) eq "ac" && $tva_opt(ac_dir) eq {}} {
  tva_cat_fail "types=ac needs Catapult's ac_types: set MGC_HOME (its shared/include is used) or ac_dir=DIR; types=tva uses hls/types instead"
}
if {[catch {tva_design_flags $tva_opt(root) $tva_opt(types) $tva_opt(eigen) $tva_opt(ac_dir)} tva_flags]} {
  tva_cat_fail $tva_flags
}
if {$tva_opt(std) ne {}} {dict set tva_flags std $tva_opt(std)}
set tva_cflags {}
foreach d [dict get $tva_flags defines] {lappend tva_cflags -D$d}

# ================================================================== project, sources, top
options defaults
file mkdir $tva_opt(work)
cd $tva_opt(work)
project new -name tva_pso_mpc
solution new -state initial
solution options defaults
solution options set /Input/CppStandard [dict get $tva_flags std]
solution options set /Input/CompilerFlags [join $tva_cflags " "]
solution options set /Input/SearchPath [concat [dict get $tva_flags include_dirs] [dict get $tva_flags system_dirs]] -append
solution options set /Output/OutputVerilog true
solution options set /Output/OutputVHDL false
foreach src [dict get $tva_flags sources] {
  solution file add $src -type C++
}
directive set -DESIGN_HIERARCHY [list $tva_design(top)]
# Reset policy of rtl/README.md: only control state is reset, datapath registers and memories not.
directive set -RESET_CLEARS_ALL_REGS no
# The RTL is built for the cycle count (one evaluator stage per clock), not for least area.
directive set -DESIGN_GOAL latency

go analyze
go compile
if {$tva_opt(stop) eq "compile"} {
  project save
  return
}

# ================================================================== technology
# Base library: the entry of Catapult's library tree for the part of tva_target.tcl
# (::tva(device), Quartus flow), as hls4ml's Catapult scripts look parts up; or techlib=.
proc tva_cat_techlib {} {
  set dev $::tva(device)
  if {$::tva_opt(techlib) ne {}} {
    eval solution library add $::tva_opt(techlib)
    return {}
  }
  set pattern /CONFIG/PARAMETERS/Quartus/PARAMETERS/Altera/PARAMETERS/*/PARAMETERS/*/PARAMETERS/$dev/LIBRARIES/*/NAME
  if {[catch {library get $pattern -match glob -ret v} names] || [llength $names] == 0} {
    tva_cat_fail "this Catapult has no library for $::tva(family) $dev (Catapult 10.x may no longer ship the family): pass techlib={<library> -- -rtlsyntool Quartus -manufacturer Altera -family {<family>} -speed <grade> -part <part>} for a family it has, with ram_libs= and ram_module= (the project's Yosys stand-in is Cyclone V, scripts/synth)"
  }
  set path [lindex [library get $pattern -match glob -ret p] 0]
  if {![regexp {/CONFIG/PARAMETERS/([^/]+)/PARAMETERS/([^/]+)/PARAMETERS/([^/]+)/PARAMETERS/([^/]+)/PARAMETERS/([^/]+)/} $path -> tool vendor family speed part]} {
    tva_cat_fail "unexpected library path $path"
  }
  solution library add [lindex $names 0] -- -rtlsyntool $tool -manufacturer $vendor -family $family -speed $speed -part $part
  return [lrange $names 1 end]
}
set tva_ram_libs [tva_cat_techlib]
if {$tva_opt(ram_libs) ne {}} {set tva_ram_libs $tva_opt(ram_libs)}
foreach lib $tva_ram_libs {
  solution library add $lib
}
go libraries

# ================================================================== clock
# The board clock (tva_board_top clk_i, 50 MHz from target.hpp) with the RTL's reset: rst_ni,
# active low, asserted asynchronously (rtl/README.md).
set tva_period $::tva(clock_period_ns)
directive set -CLOCKS [list clk_i [list -CLOCK_PERIOD $tva_period -CLOCK_EDGE rising \
  -CLOCK_HIGH_TIME [expr {$tva_period / 2.0}] -CLOCK_OFFSET 0.0 -CLOCK_UNCERTAINTY 0.0 \
  -RESET_KIND async -RESET_ASYNC_NAME rst_ni -RESET_ASYNC_ACTIVE low \
  -RESET_SYNC_NAME rst -RESET_SYNC_ACTIVE high -ENABLE_NAME {} -ENABLE_ACTIVE high]]

go assembly
if {$tva_opt(stop) eq "assembly"} {
  project save
  return
}
set tva_design_path [solution get -name]

# ================================================================== loops
# Deepest nesting searched below the design: core, the main loop, ITERATIONS, PARTICLES, the
# inlined repair and cost, the repair passes, their wheel loops.
set tva_loop_depth 10

# Matches of <design>/<any depth>/FORM/ENTRY in the directive database, ENTRY stripped: the
# objects named FORM (a glob) at any depth below the design.
proc tva_cat_glob_below {design form entry} {
  set found {}
  set prefix $design
  for {set depth 0} {$depth < $::tva_loop_depth} {incr depth} {
    foreach p [directive get -match glob -checkpath 0 -ret p $prefix/$form/$entry] {
      lappend found [join [lrange [split $p /] 0 end-1] /]
    }
    append prefix /*
  }
  return $found
}

# Every loop of the compiled design named LABEL, LABEL#n, <function>:LABEL or
# <function>:LABEL#n (each loop has a PIPELINE_INIT_INTERVAL entry in the directive database).
proc tva_cat_find_loops {design label} {
  set found {}
  foreach form [list $label *:$label $label#* *:$label#*] {
    lappend found {*}[tva_cat_glob_below $design $form PIPELINE_INIT_INTERVAL]
  }
  return [lsort -unique $found]
}

# directive on every loop of the label; rtl = the module and stage that realises it.
proc tva_cat_loop {label option value rtl} {
  set loops [tva_cat_find_loops $::tva_design_path $label]
  if {[llength $loops] == 0} {
    tva_cat_fail "loop label $label: no loop of that name in $::tva_design_path (labels live in $::tva_design(loop_sources))"
  }
  foreach loop $loops {
    logfile message "tva: $loop $option $value (RTL: $rtl)\n" info
    directive set $loop $option $value
  }
}

# Initiation intervals. The evaluator takes a particle every ::tva(eval_interval) clocks
# (cycle_model.hpp iteration_cycles() = P eval_interval). The set-up is not pipelined: its
# wheels run one after the other on one product engine (cycle_model.hpp SET-UP: one product per
# clock), a fixed property of rtl/setup/tva_setup.sv, so tva_target.tcl has no entry for it.
set tva_ii $::tva(eval_interval)
set tva_setup_ii 0

# ---- set-up (rtl/setup/tva_setup.sv, ::tva(setup_cycles) cycles), setup_model() and its parts
# tva_setup: the wheels one after the other (the wheel body steps of cycle_model.hpp), every
# product one step of the one 36 x 54-bit engine, its narrowing selected by the step; the
# Newton steps of 1/V, 1/h, 1/y and the 2^f polynomials of the exps are engine steps too.
tva_cat_loop SETUP_WHEELS -PIPELINE_INIT_INTERVAL $tva_setup_ii \
  "tva_setup wheel body, one engine step per product, wheel i after wheel i-1"
# tva_setup steps v_normalise / h, y normalisation: the leading-one search is one priority encoder.
tva_cat_loop LEADING_ONE -UNROLL yes "tva_setup normalise steps, priority encoder"
# tva_setup: each Newton step is two engine steps (m y; y (2 - m y)).
tva_cat_loop NEWTON -UNROLL yes "tva_setup Newton steps, two engine steps each"
# tva_setup: the t_prev clamps (prologue step 0 / wheel step 0).
tva_cat_loop CLAMP_TPREV -UNROLL yes "tva_setup t_prev clamps"
# rtl/setup/tva_setup_sca.sv: the SCA warm start of all wheels, one edge after step sca_d.
tva_cat_loop SCA_WHEELS -UNROLL yes "tva_setup_sca, four wheels"
# tva_setup: G_k, M_m, X_j and MzX_j after each wheel's body (four engine steps per horizon step).
tva_cat_loop RESPONSE_WHEELS -PIPELINE_INIT_INTERVAL $tva_setup_ii \
  "tva_setup response-form steps 38 .. 38 + 4 H - 1 of each wheel"
# tva_setup steps 38 + 2k: G_k = Phi G_{k-1}, one engine step each.
tva_cat_loop RESPONSE_G -UNROLL yes "tva_setup steps 38 + 2k, one engine step per product"
# tva_setup steps 38 + 2H + 2j: X_j = Phi X_{j-1}, one engine step each.
tva_cat_loop RESPONSE_X -UNROLL yes "tva_setup steps 38 + 2H + 2j, one engine step per product"
# tva_setup steps 39 + 2H + 2j: g_i X_{j,i} joins the running MzX_j sums, wheel 3 rounds.
tva_cat_loop RESPONSE_MZ -UNROLL yes "tva_setup steps 39 + 2H + 2j, running sums, wheel 3 rounds"

# ---- iteration 0 (rtl/swarm/tva_swarm.sv slots 0..P-1 of it = 0, evaluator in init mode)
# tva_swarm + tva_pso_eval stage 1: particle p enters at slot p (EvalModeInitRandom).
tva_cat_loop INIT_PARTICLES -PIPELINE_INIT_INTERVAL $tva_ii \
  "tva_swarm slot p of iteration 0, tva_pso_eval stage 1"
# rtl/rng/tva_rng_bank.sv: the nine lanes step together, one draw per particle (rand_next_o).
tva_cat_loop INIT_DRAW -UNROLL yes "tva_rng_bank, all lanes in one clock"
# tva_pso_eval stages 1-2: one tva_eval_move per coordinate (lo + R u, v = 0).
tva_cat_loop INIT_DIMS -UNROLL yes "tva_eval_move x Dims, stages 1-2"
# tva_swarm: particles 0-2 enter as EvalModeInitGiven; the position is the previous plan (the ub
# read register, (u1, u2, u2)), t_prev or SCA through tva_eval_t2c (u_t2c). No loop in the RTL.
tva_cat_loop WARM_SHIFT -UNROLL yes "tva_swarm warm start 0 from the ub read register"
tva_cat_loop WARM_HOLD -UNROLL yes "tva_swarm warm starts 1-2 (t_prev, SCA held)"
tva_cat_loop WARM_LOAD -UNROLL yes "tva_swarm u_t2c, EvalModeInitGiven for particles 0-2"
# tva_pso_eval stages 3-13 and tva_swarm stage 14 (x, v, fb, xb, ub written for every particle
# of iteration 0, the running gbest: the commit in the loop). The RTL runs INIT_PARTICLES and
# INIT_EVAL as one pass of the evaluator.
tva_cat_loop INIT_EVAL -PIPELINE_INIT_INTERVAL $tva_ii \
  "tva_pso_eval stages 3-13, tva_swarm stage 14 of iteration 0"

# ---- iterations 1..I+N (tva_swarm it counter; delayed gbest)
# tva_swarm: an iteration is P eval_interval slots and the next one follows without a gap (a
# move sees the gbest of gbest_delay evaluations before it, ring_): not pipelined across
# iterations here, not unrolled.
tva_cat_loop ITERATIONS -PIPELINE_INIT_INTERVAL 0 \
  "tva_swarm it counter, ::tva(iteration_cycles) slots per iteration"
tva_cat_loop ITERATIONS -UNROLL no "tva_swarm it counter, one iteration at a time"
# tva_swarm slot p: x, v, xb of particle p read one edge earlier (registered RAM reads),
# tva_pso_eval stages 1-13 (L - 1 register stages) in EvalModeMove, a particle over eval_interval
# clocks (two per horizon step).
tva_cat_loop PARTICLES -PIPELINE_INIT_INTERVAL $tva_ii \
  "tva_swarm slot p, tva_pso_eval stages 1-13"
tva_cat_loop MOVE_DRAW -UNROLL yes "tva_rng_bank, all lanes in one clock"
# tva_pso_eval stages 1-2: one tva_eval_move per coordinate (c r, w v, differences | v', x').
tva_cat_loop MOVE_DIMS -UNROLL yes "tva_eval_move x Dims, stages 1-2"
# Pattern-search iterations (EvalModePattern): tva_swarm's candidate offsets (+-delta on two
# coordinates), then the same tva_eval_move units with gbest + offset.
tva_cat_loop PATTERN_DIMS -UNROLL yes "tva_swarm pattern offsets, all coordinates at once"
tva_cat_loop OFFSET_DIMS -UNROLL yes "tva_eval_move x Dims, stages 1-2 (EvalModePattern)"
# tva_pso_eval stages 3-7: the steps one after the other, two clocks each (one tva_eval_c2t,
# stage 3; repair unit A for passes 1 and 2, unit B for pass 3, stages 4-6; tva_eval_t2c and the
# wheel-pair register, stage 7); unrolled, Catapult shares the units at II eval_interval.
tva_cat_loop REPAIR_STEPS -UNROLL yes "tva_eval_c2t / tva_eval_repair_pass / tva_eval_t2c, one step per two clocks"
tva_cat_loop CLAMP -UNROLL yes "tva_eval_c2t box clamp, stage 3"
# tva_pso_eval stages 4, 5, 6: one tva_eval_repair_pass register stage per pass (units A, A, B).
tva_cat_loop REPAIR_PASS -UNROLL yes "tva_eval_repair_pass, stages 4-6 (one per pass)"
tva_cat_loop FREE_WHEELS -UNROLL yes "tva_eval_repair_pass, free-wheel flags of all wheels"
tva_cat_loop MOVE_WHEELS -UNROLL yes "tva_eval_repair_pass, all wheels moved in one stage"
# rtl/swarm/tva_eval_cost.sv stages 8-13 (six register stages of cost(), one wheel pair per clock).
tva_cat_loop SQUARES -UNROLL yes "tva_eval_cost stage 8 (u^2, du^2) and their sums"
tva_cat_loop SQUARES_WHEELS -UNROLL yes "tva_eval_cost stage 8, one wheel pair per clock"
tva_cat_loop STEPS -UNROLL yes "tva_eval_cost stages 8-13, the steps two clocks apart"
tva_cat_loop WHEELS -UNROLL yes "tva_eval_cost stages 8-10, two wheel pairs one clock apart"
tva_cat_loop LAGS -UNROLL yes "tva_eval_cost stage 8 products G u, M u; stage 9 exact sums"

# ================================================================== memories and registers
# Every resource named <member>:rsc or <path>.<member>:rsc below the design.
proc tva_cat_find_resources {design member} {
  set found {}
  foreach form [list $member:rsc *.$member:rsc] {
    lappend found {*}[tva_cat_glob_below $design $form MAP_TO_MODULE]
  }
  return [lsort -unique $found]
}

# RAM: one particle per word (the elements of a particle side by side), width from the package.
proc tva_cat_ram {member word_width rtl} {
  set rscs [tva_cat_find_resources $::tva_design_path $member]
  if {[llength $rscs] == 0} {
    tva_cat_fail "array $member: no resource $member:rsc in $::tva_design_path (member of PsoMpcT in hls/alloc/pso_mpc.hpp)"
  }
  foreach rsc $rscs {
    logfile message "tva: $rsc RAM $::tva_opt(ram_module), $word_width-bit words (RTL: $rtl)\n" info
    if {$::tva_opt(ram_module) ne "auto"} {
      directive set $rsc -MAP_TO_MODULE $::tva_opt(ram_module)
    }
    directive set $rsc -PACKING_MODE sidebyside
    directive set [string range $rsc 0 end-4] -WORD_WIDTH $word_width
  }
}

proc tva_cat_registers {member rtl} {
  set rscs [tva_cat_find_resources $::tva_design_path $member]
  if {[llength $rscs] == 0} {
    tva_cat_fail "array $member: no resource $member:rsc in $::tva_design_path (member of PsoMpcT in hls/alloc/pso_mpc.hpp)"
  }
  foreach rsc $rscs {
    logfile message "tva: $rsc registers (RTL: $rtl)\n" info
    directive set $rsc -MAP_TO_MODULE {[Register]}
  }
}

# Word lengths of the memories (tva_target.tcl, from the C++ types the RTL's package has too).
set tva_pos_word $::tva(mem_pos_bits)
set tva_vel_word $::tva(mem_vel_bits)
set tva_plan_word $::tva(mem_plan_bits)
set tva_cost_word $::tva(mem_cost_bits)
# rtl/swarm/tva_swarm.sv: five tva_ram_1w1r (one write port, registered read, no reset).
tva_cat_ram x_ $tva_pos_word "tva_swarm u_x_mem (tva_ram_1w1r, Particles x Dims PosW)"
tva_cat_ram v_ $tva_vel_word "tva_swarm u_v_mem (tva_ram_1w1r, Particles x Dims VelW)"
tva_cat_ram xb_ $tva_pos_word "tva_swarm u_xb_mem (tva_ram_1w1r, personal best positions)"
tva_cat_ram ub_ $tva_plan_word "tva_swarm u_ub_mem (tva_ram_1w1r, personal best plans)"
tva_cat_ram fb_ $tva_cost_word "tva_swarm u_fb_mem (tva_ram_1w1r, personal best costs)"
# rtl/rng/tva_rng_bank.sv: the nine lane states are flip-flops (reset / reseed load the seeds).
tva_cat_registers lanes_ "tva_rng_bank, tva_xoshiro128pp_lane state registers"
# tva_swarm: the previous plan is the ub read register, kept after the last read of a solve.
tva_cat_registers prev_ "tva_swarm u_ub_mem read register (warm start of particle 0)"
tva_cat_registers ring_ "tva_swarm gpos_run_q / gpos_cur_q (the running gbest position and its latch)"

go architect
if {$tva_opt(stop) eq "architect"} {
  project save
  return
}
go allocate
go schedule
go dpfsm
go extract
project save
logfile message "tva: RTL schedule to compare: $::tva(setup_cycles) set-up + ([expr {$::tva(iterations) + 1}] x $::tva(iteration_cycles)) swarm cycles, $::tva(solve_cycles) per solve\n" info
