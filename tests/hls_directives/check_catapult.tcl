# check_catapult.tcl - runs hls/directives/catapult.tcl against stub Catapult commands
# (catapult_stub.tcl) and checks the directives it gives against the C++ design and the generated
# target file. Exit status 0 = every check passed.
#
#   tclsh check_catapult.tcl --root DIR --gen DIR --work DIR --case CASE
#     --root   repository root
#     --gen    generated folder (tva_target.tcl, tva_cfg_pkg.sv), e.g. build/rtl/generated
#     --work   scratch folder (created; the Catapult "project" and the broken copies go there)
#     --eigen  Eigen headers (optional; default: design.tcl's)
#     --case   normal         the script as it is, on the generated target
#              follow-target  the script on a copy of the target with eval_interval + 1 and the
#                             clock period doubled: every II and the clock must follow
#              broken         broken copies of the script (misspelt label, dropped directive,
#                             typed II, typed clock period, no RAM module): each must be caught
#     --help   this text
# Checks (normal, follow-target): the script runs through with no unknown command; one clock,
# period = ::tva(clock_period_ns), high time half of it; every loop label a directive names is a
# label of the design sources (design.tcl loop_sources); every loop marked
# hls_pipeline_init_interval gets -PIPELINE_INIT_INTERVAL = ::tva(eval_interval), every loop
# marked hls_unroll yes gets -UNROLL yes and no pipeline; no loop gets two values of one
# directive; the design files added exist and are design.tcl's sources, the top is the function
# the header declares, -DTVA_HLS_SYNTHESIS is among the compile flags; the flow runs its stages in
# order with the clock before assembly and the loop and memory directives between assembly and
# architect; x_ v_ xb_ ub_ fb_ are mapped to the RAM module with one particle per word (widths
# from tva_cfg_pkg.sv), lanes_ and prev_ to registers, all of them members of PsoMpcT; every
# label a directive names is in the table of hls/directives/README.md.

set here [file dirname [file normalize [info script]]]
source [file join $here design_source.tcl]
source [file join $here catapult_stub.tcl]

proc usage {} {
  set f [open [info script] r]
  foreach l [split [read $f] \n] {
    if {![string match "#*" $l]} break
    puts [string range $l 2 end]
  }
  close $f
}

array set opt {root {} gen {} work {} case {} eigen {}}
set args $argv
while {[llength $args]} {
  set args [lassign $args a]
  switch -- $a {
    --help - -h {usage; exit 0}
    --root - --gen - --work - --case - --eigen {
      if {![llength $args]} {puts stderr "check_catapult: $a needs a value"; exit 2}
      set args [lassign $args opt([string range $a 2 end])]
    }
    default {puts stderr "check_catapult: unknown argument '$a' (--help)"; exit 2}
  }
}
foreach k {root gen work case} {
  if {$opt($k) eq {}} {puts stderr "check_catapult: --$k is required (--help)"; exit 2}
}
if {$opt(case) ni {normal follow-target broken}} {
  puts stderr "check_catapult: --case must be normal, follow-target or broken"; exit 2
}
set root [file normalize $opt(root)]
set gen [file normalize $opt(gen)]
set work [file normalize $opt(work)]
foreach f [list $gen/tva_target.tcl $gen/tva_cfg_pkg.sv $root/hls/directives/catapult.tcl] {
  if {![file isfile $f]} {puts stderr "check_catapult: $f not found"; exit 2}
}
file delete -force $work
file mkdir $work

# ------------------------------------------------------------------ the design, read from its files
source [file join $root hls directives design.tcl]
set loop_files [lmap f $tva_design(loop_sources) {file join $root $f}]
set loops [ds_loops $loop_files]
set members [ds_members [file join $root hls alloc pso_mpc.hpp]]
set design_sources [lmap f $tva_design(sources) {file normalize [file join $root $f]}]
set ram_module stub_Altera_RAMS.RAM_1R1W_RBW

proc read_target {file} {
  set i [interp create]
  $i eval [list source $file]
  set t [$i eval {array get ::tva}]
  interp delete $i
  return $t
}

# ------------------------------------------------------------------ checks of one run
# Returns the list of failures (empty = all checks passed).
proc check_run {result target_file} {
  global loops members design_sources root ram_module tva_design
  array set tva [read_target $target_file]
  set fails {}
  set err [dict get $result error]
  if {$err ne {}} {lappend fails "the script stopped: $err"}
  foreach u [dict get $result unknown] {lappend fails "unknown command called: $u"}
  set calls [dict get $result calls]

  # flow stages and where the directives are given
  set stages {}
  set pos 0
  set clock_at {}
  set assembly_at {}
  set architect_at {}
  set loop_dirs {}
  set mem_dirs {}
  foreach c $calls {
    incr pos
    lassign $c cmd sub
    if {$cmd eq "go"} {
      lappend stages $sub
      if {$sub eq "assembly"} {set assembly_at $pos}
      if {$sub eq "architect"} {set architect_at $pos}
    }
    if {$cmd eq "directive" && $sub eq "set"} {
      set rest [lrange $c 2 end]
      if {[lindex $rest 0] eq "-CLOCKS"} {lappend clock_at $pos; set clocks [lindex $rest 1]}
      if {[llength $rest] == 3 && [lindex $rest 1] in {-UNROLL -PIPELINE_INIT_INTERVAL}} {
        lappend loop_dirs [list $pos {*}$rest]
      }
      if {[llength $rest] == 3 && [lindex $rest 1] in {-MAP_TO_MODULE -PACKING_MODE -WORD_WIDTH}} {
        lappend mem_dirs [list $pos {*}$rest]
      }
    }
  }
  set expected {analyze compile libraries assembly architect allocate schedule dpfsm extract}
  if {$err eq {} && $stages ne $expected} {
    lappend fails "flow stages are '$stages', expected '$expected'"
  }

  # clock
  if {[llength $clock_at] != 1} {
    lappend fails "expected one directive set -CLOCKS, got [llength $clock_at]"
  } else {
    if {[llength $clocks] != 2} {lappend fails "-CLOCKS must name one clock: $clocks"}
    set copts [lindex $clocks 1]
    set period [dict get $copts -CLOCK_PERIOD]
    if {$period != $tva(clock_period_ns)} {
      lappend fails "clock period $period, ::tva(clock_period_ns) is $tva(clock_period_ns)"
    }
    if {[dict get $copts -CLOCK_HIGH_TIME] != $tva(clock_period_ns) / 2.0} {
      lappend fails "clock high time [dict get $copts -CLOCK_HIGH_TIME] is not half the period"
    }
    if {$assembly_at ne {} && [lindex $clock_at 0] > $assembly_at} {
      lappend fails "the clock is set after go assembly"
    }
  }

  # loop directives: labels, placement, values
  array set given {}
  foreach d $loop_dirs {
    lassign $d at path option value
    set label [ds_path_label $path]
    if {![dict exists $loops $label]} {
      lappend fails "directive $option on $path: label $label is not a loop label of $tva_design(loop_sources)"
      continue
    }
    if {$assembly_at eq {} || $architect_at eq {} || $at < $assembly_at || $at > $architect_at} {
      lappend fails "directive $option on $path is not between go assembly and go architect"
    }
    lappend given($label,$option) $value
  }
  foreach key [array names given] {
    if {[llength [lsort -unique $given($key)]] > 1} {
      lassign [split $key ,] label option
      lappend fails "$label gets $option with different values: $given($key)"
    }
  }
  dict for {label info} $loops {
    foreach p [dict get $info pragmas] {
      if {[regexp {^hls_pipeline_init_interval\s+([0-9]+)$} $p]} {
        if {![info exists given($label,-PIPELINE_INIT_INTERVAL)]} {
          lappend fails "$label is marked hls_pipeline_init_interval in the source but gets no -PIPELINE_INIT_INTERVAL"
        } elseif {[lindex $given($label,-PIPELINE_INIT_INTERVAL) 0] != $tva(eval_interval)} {
          lappend fails "$label: -PIPELINE_INIT_INTERVAL [lindex $given($label,-PIPELINE_INIT_INTERVAL) 0], ::tva(eval_interval) is $tva(eval_interval)"
        }
      }
      if {$p eq "hls_unroll yes"} {
        if {![info exists given($label,-UNROLL)] || [lindex $given($label,-UNROLL) 0] ne "yes"} {
          lappend fails "$label is marked hls_unroll yes in the source but gets no -UNROLL yes"
        }
        if {[info exists given($label,-PIPELINE_INIT_INTERVAL)] &&
            [lindex $given($label,-PIPELINE_INIT_INTERVAL) 0] != 0} {
          lappend fails "$label is unrolled and also pipelined"
        }
      }
    }
  }

  # design files, top, flags
  set added {}
  set flags {}
  set top {}
  foreach c $calls {
    if {[lrange $c 0 2] eq {solution file add}} {
      set f [lindex $c 3]
      if {![file isfile $f]} {lappend fails "solution file add $f: no such file"}
      if {[lrange $c 4 end] ne {-type C++}} {lappend fails "solution file add $f: not -type C++"}
      lappend added [file normalize $f]
    }
    if {[lrange $c 0 3] eq {solution options set /Input/CompilerFlags}} {set flags [lindex $c 4]}
    if {[lrange $c 0 3] eq {solution options set /Input/SearchPath}} {
      foreach d [lindex $c 4] {
        if {![file isdirectory $d]} {lappend fails "search path $d does not exist"}
      }
    }
    if {[lrange $c 0 2] eq {directive set -DESIGN_HIERARCHY}} {set top [lindex $c 3]}
  }
  if {[lsort $added] ne [lsort $design_sources]} {
    lappend fails "files added: '$added', design.tcl sources: '$design_sources'"
  }
  if {"-DTVA_HLS_SYNTHESIS" ni $flags} {lappend fails "compile flags '$flags' lack -DTVA_HLS_SYNTHESIS"}
  set hdr [join [ds_read_code [file join $root hls alloc pso_mpc.hpp]] \n]
  if {[llength $top] != 1 || ![regexp {^tva::hls::([A-Za-z_0-9]+)$} [lindex $top 0] -> fn] ||
      ![regexp {namespace tva::hls \{} $hdr] || ![regexp "\\mvoid $fn\\(" $hdr]} {
    lappend fails "top '$top' is not a function declared in namespace tva::hls of hls/alloc/pso_mpc.hpp"
  }

  # memories and registers
  set pkg [file join [file dirname $target_file] tva_cfg_pkg.sv]
  set dims [ds_pkg_param $pkg Dims]
  set width(x_) [expr {$dims * [ds_pkg_param $pkg PosW]}]
  set width(v_) [expr {$dims * [ds_pkg_param $pkg VelW]}]
  set width(xb_) $width(x_)
  set width(ub_) [expr {[ds_pkg_param $pkg Horizon] * [ds_pkg_param $pkg Wheels] * [ds_pkg_param $pkg TorqueW]}]
  set width(fb_) [ds_pkg_param $pkg CostW]
  array set mapped {}
  foreach d $mem_dirs {
    lassign $d at path option value
    if {$assembly_at eq {} || $architect_at eq {} || $at < $assembly_at || $at > $architect_at} {
      lappend fails "directive $option on $path is not between go assembly and go architect"
    }
    set leaf [lindex [split $path /] end]
    regsub {:rsc$} $leaf {} leaf
    regsub {^.*\.} $leaf {} member
    if {$member ni $members} {
      lappend fails "directive $option on $path: $member is not a member of PsoMpcT"
      continue
    }
    set mapped($member,$option) $value
  }
  foreach m {x_ v_ xb_ ub_ fb_} {
    if {$m ni $members} {lappend fails "PsoMpcT has no member $m (the RTL's memories)"; continue}
    if {![info exists mapped($m,-MAP_TO_MODULE)] || $mapped($m,-MAP_TO_MODULE) ne $ram_module} {
      lappend fails "$m is not mapped to the RAM module $ram_module"
    }
    if {![info exists mapped($m,-WORD_WIDTH)] || $mapped($m,-WORD_WIDTH) != $width($m)} {
      lappend fails "$m: word width [expr {[info exists mapped($m,-WORD_WIDTH)] ? $mapped($m,-WORD_WIDTH) : {none}}], one particle is $width($m) bits"
    }
  }
  foreach m {lanes_ prev_} {
    if {![info exists mapped($m,-MAP_TO_MODULE)] || $mapped($m,-MAP_TO_MODULE) ne {[Register]}} {
      lappend fails "$m is not mapped to registers"
    }
  }

  # the README table names every label the script gives a directive
  set f [open [file join $root hls directives README.md] r]
  set readme [read $f]
  close $f
  foreach label [lsort -unique [lmap key [array names given] {lindex [split $key ,] 0}]] {
    if {![regexp "\\| `$label` \\|" $readme]} {
      lappend fails "hls/directives/README.md has no table row for $label"
    }
  }
  return $fails
}

proc run_script {script gen db_mode {extra {}}} {
  global root work ram_module opt
  set argv [list root=$root gen=$gen work=$work/project types=tva ram_module=$ram_module]
  if {$opt(eigen) ne {}} {lappend argv eigen=$opt(eigen)}
  lappend argv {*}$extra
  return [stub_run $script $argv $db_mode]
}

proc report {name fails} {
  if {[llength $fails]} {
    puts "FAIL $name"
    foreach f $fails {puts "  - $f"}
    return 1
  }
  puts "ok   $name"
  return 0
}

# A copy of the generated folder with eval_interval + 1 and the clock period doubled.
proc shifted_target {} {
  global gen work
  array set tva [read_target $gen/tva_target.tcl]
  set dir $work/gen_shifted
  file mkdir $dir
  file copy -force $gen/tva_cfg_pkg.sv $dir/tva_cfg_pkg.sv
  set f [open $gen/tva_target.tcl r]
  set text [read $f]
  close $f
  set ii [expr {$tva(eval_interval) + 1}]
  set iter [expr {$tva(particles) * $ii}]
  set solve [expr {$tva(solve_cycles) + ($tva(iterations) + 1) * ($iter - $tva(iteration_cycles))}]
  append text "# shifted by tests/hls_directives/check_catapult.tcl\n"
  append text "set ::tva(eval_interval) $ii\nset ::tva(iteration_cycles) $iter\n"
  append text "set ::tva(solve_cycles) $solve\n"
  append text "set ::tva(clock_period_ns) [expr {2 * $tva(clock_period_ns)}]\n"
  append text "set ::tva(clock_hz) [expr {$tva(clock_hz) / 2}]\n"
  set f [open $dir/tva_target.tcl w]
  puts -nonewline $f $text
  close $f
  return $dir
}

# A copy of catapult.tcl (with design.tcl beside it) with `from` replaced by `to` once.
proc broken_copy {name from to} {
  global root work
  set f [open $root/hls/directives/catapult.tcl r]
  set text [read $f]
  close $f
  set i [string first $from $text]
  if {$i < 0} {error "cannot make the broken copy '$name': '$from' is not in catapult.tcl"}
  set text [string replace $text $i [expr {$i + [string length $from] - 1}] $to]
  set dir $work/broken_$name
  file mkdir $dir
  file copy -force $root/hls/directives/design.tcl $dir/design.tcl
  set f [open $dir/catapult.tcl w]
  puts -nonewline $f $text
  close $f
  return $dir/catapult.tcl
}

# ------------------------------------------------------------------ main
array set target [read_target $gen/tva_target.tcl]
stub_db_build [dict keys $loops] $members
stub_libtree_build $target(family) $target(device)
set script $root/hls/directives/catapult.tcl
set status 0
if {[llength $::ds_unlabelled_marked]} {
  puts "FAIL source: marked loops without a label (a directive cannot name them): $::ds_unlabelled_marked"
  set status 1
}

switch -- $opt(case) {
  normal {
    set result [run_script $script $gen strict]
    set status [expr {[report "catapult.tcl on $gen/tva_target.tcl" [check_run $result $gen/tva_target.tcl]] || $status}]
    set n 0
    foreach c [dict get $result calls] {
      if {[lrange $c 0 1] eq {directive set}} {incr n}
    }
    puts "     [dict size $loops] loop labels in the source, $n directive set calls"
  }
  follow-target {
    set shifted [shifted_target]
    set result [run_script $script $shifted strict]
    set status [expr {[report "catapult.tcl on the shifted target (eval_interval + 1, period x 2)" [check_run $result $shifted/tva_target.tcl]] || $status}]
  }
  broken {
    set shifted [shifted_target]
    # Each case: name, from, to, target folder, db mode, settings, what the failure must mention.
    foreach {name from to tgen mode extra expect} [list \
        label_strict "tva_cat_loop PARTICLES " "tva_cat_loop PARTICELS " $gen strict {} PARTICELS \
        label_checked "tva_cat_loop PARTICLES " "tva_cat_loop PARTICELS " $gen permissive {} PARTICELS \
        dropped_unroll "tva_cat_loop INIT_DRAW " "# tva_cat_loop INIT_DRAW " $gen strict {} INIT_DRAW \
        typed_ii {set tva_ii $::tva(eval_interval)} "set tva_ii $target(eval_interval)" $shifted strict {} PIPELINE_INIT_INTERVAL \
        typed_clock {set tva_period $::tva(clock_period_ns)} "set tva_period $target(clock_period_ns)" $shifted strict {} "clock period" \
        no_ram_module {} {} $gen strict {ram_module=} ram_module] {
      if {$from eq {}} {
        set copy $script
      } else {
        set copy [broken_copy $name $from $to]
      }
      set result [run_script $copy $tgen $mode $extra]
      set fails [check_run $result $tgen/tva_target.tcl]
      set caught [expr {[llength $fails] > 0 && [string first $expect [join $fails \n]] >= 0}]
      if {$caught} {
        puts "ok   broken copy '$name' caught: [lindex $fails 0]"
      } else {
        puts "FAIL broken copy '$name' not caught (expected a failure naming '$expect'); failures: $fails"
        set status 1
      }
    }
  }
}
exit $status
