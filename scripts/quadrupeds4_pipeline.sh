#!/usr/bin/env bash
# Issue 10, experiment 2 end to end within one wall-clock budget: one URMA policy for four
# quadrupeds (unitree_a1, unitree_go1, unitree_go2, anymal_c), trained on a CPU.
#
#   1. one single-robot MLP teacher per robot (`urma train --arch single`, 440 iterations =
#      1.8M steps each);
#   2. DAgger distillation of the four teachers into one URMA student (`urma distill`);
#   3. PPO on the same run folder (`urma train --resume`) until the budget is spent: SIGTERM,
#      which the trainer answers by finishing its iteration and saving a checkpoint. Without
#      domain randomisation (`urma distill --randomize-after`, default 20M steps per robot, far
#      past what 2 hours reach): switched on at the cpu preset's 3M, 100 minutes in, it cut the
#      mean training episode from ~950 to ~410 of 1000 steps for the rest of the budget and
#      made the unrandomised policy fall more (docs/results, sessions 6 and 7).
#
# Every checkpoint PPO writes is copied to OUT/kept/ (the run keeps only its last three), so
# that any point of the run can be evaluated afterwards. Times go to OUT/times.txt.
#
#   usage: scripts/quadrupeds4_pipeline.sh OUT [BUDGET_MINUTES=120]
#   env:   URMA="python -m urma_cli" to run a checkout without installing it;
#          TEACHER_ITERATIONS=N for longer teachers (default 440 = 1.8M steps each; a Go2-only
#          student falls as its teacher does, and Go2's MLP needed ~1,800 = 7.4M steps to stop
#          falling: docs/results, session 17); DISTILL_STEPS=N (default 400000);
#          RANDOMIZE_AFTER=N to randomise the PPO phase from N steps per robot;
#          ACTOR_LIN_VEL=1 to give the teachers' and the student's actors the trunk's linear
#          velocity (`urma train --actor-lin-vel`);
#          NO_REWARD_CLIP=1 to train the student's PPO on the signed reward (`urma distill
#          --no-reward-clip`, which the PPO continuation reads from config.yaml; the teachers
#          keep the paper's; docs/results, session 15);
#          TEACHER_ROOT=DIR to skip step 1 and distil the teachers kept in DIR, one folder
#          <robot>_mlp_* per robot (docs/results/teachers: MLPs of 7.3-8.0M steps, session 18)
set -euo pipefail

out=${1:?usage: $0 OUT [BUDGET_MINUTES]}
budget_min=${2:-120}
urma=${URMA:-urma}
robots=(unitree_a1 unitree_go1 unitree_go2 anymal_c)
teacher_iterations=${TEACHER_ITERATIONS:-440}
distill_steps=${DISTILL_STEPS:-400000}
randomize_after=${RANDOMIZE_AFTER:-20000000}
obs_flags=()
if [[ "${ACTOR_LIN_VEL:-0}" == 1 ]]; then obs_flags=(--actor-lin-vel); fi
reward_flags=()
if [[ "${NO_REWARD_CLIP:-0}" == 1 ]]; then reward_flags=(--no-reward-clip); fi

mkdir -p "$out/runs" "$out/kept"
start=$(date +%s)
deadline=$((start + budget_min * 60))
stamp() { echo "$(date -u +%FT%TZ) $(( $(date +%s) - start ))s $*" | tee -a "$out/times.txt"; }
run_logged() {  # run_logged LOG CMD...: the command's output goes to LOG; on failure its last lines are shown
    local log=$1; shift
    "$@" > "$log" 2>&1 || { echo "$0: failed ($log):" >&2; tail -n 5 "$log" >&2; exit 1; }
}

stamp "start, budget ${budget_min} min"
teachers=()
for r in "${robots[@]}"; do
    if [[ -n "${TEACHER_ROOT:-}" ]]; then
        shopt -s nullglob; found=("$TEACHER_ROOT/${r}"_mlp_*/); shopt -u nullglob
        if (( ${#found[@]} != 1 )); then
            echo "$0: $TEACHER_ROOT: expected one folder ${r}_mlp_* (found ${#found[@]})" >&2; exit 1
        fi
        teachers+=(--teacher "${found[0]%/}")
        stamp "teacher $r: ${found[0]%/}"
        continue
    fi
    run_logged "$out/teacher_$r.log" $urma train --robots "$r" --arch single --preset cpu \
        --max-iterations "$teacher_iterations" --run-dir "$out/runs/teacher_$r" "${obs_flags[@]}" -q
    teachers+=(--teacher "$out/runs/teacher_$r")
    stamp "teacher $r done"
done

run_logged "$out/distill.log" $urma distill "${teachers[@]}" --steps "$distill_steps" \
    --randomize-after "$randomize_after" --run-dir "$out/runs/quads4" "${obs_flags[@]}" "${reward_flags[@]}" -q
stamp "distillation done"

left=$((deadline - $(date +%s) - 90))   # 90 s for the last iteration and its checkpoint
if (( left <= 0 )); then stamp "no time left for PPO"; exit 1; fi
timeout -s TERM "$left" $urma train --resume --run-dir "$out/runs/quads4" -q > "$out/ppo.log" 2>&1 &
ppo=$!
while kill -0 "$ppo" 2>/dev/null; do
    cp -n "$out"/runs/quads4/checkpoints/ckpt_* "$out/kept/" 2>/dev/null || true
    sleep 30
done
status=0; wait "$ppo" || status=$?
cp -n "$out"/runs/quads4/checkpoints/ckpt_* "$out/kept/" 2>/dev/null || true
stamp "PPO stopped (exit $status; 124 = stopped by the budget)"
