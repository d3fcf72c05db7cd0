#!/usr/bin/env bash
# The shipped networks, from nothing: records the training and held-out data, trains SpeedNet
# (vanilla, LSTM, LSTM + Lp with the end-to-end phase) and LateralNet, and scores them offline.
# Then two on-policy rounds (DAgger): the round-k networks drive the training tracks while the
# expert labels what they see (record --policy net), and round k+1 goes on from round k on the
# expert and all on-policy data together (round 2: SpeedNet; LateralNet is trained again from
# scratch with lanes of other widths, round 0's recipe, on round 2's data, then fine-tuned with
# steeper chicanes: round 3; SpeedNet round 3 goes on from round 2 with a third on-policy round and
# the width-varied data). This is the exact pipeline docs/results.md reports ("How the models
# were made"); the shipped models are MODELS/round3/speednet, MODELS/round2/lateralnet_r3 and
# round 0's speednet_vanilla and speednet_lstm (assets/models).
#
#   scripts/train_models.sh DATA MODELS        # e.g. scripts/train_models.sh /work/data /work/models
#
# Training data: procedural tracks of seeds 1-12 (seeds 9001-9999 are held out, see
# assets/tracks/heldout/README.md), each driven both ways round, one lap each, plus 10 laps of the
# replica; one expert style (normal). Held-out data: other seeds, the replica (6 laps) and three
# tracks of the held-out suite (2 laps each), style normal, no lateral augmentation.
# A step whose output exists is skipped, so a stopped run goes on where it was (delete a model's
# files to train it again). BUILD_DIR (build), THREADS (2) and ROUNDS (2; 0 or 1 stops after
# that round) can be set; ~3.5 h on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
DATA=${1:?usage: scripts/train_models.sh DATA MODELS}
MODELS=${2:?usage: scripts/train_models.sh DATA MODELS}
SP=${BUILD_DIR:-build}/bin/speedpilot
THREADS=${THREADS:-2}
export OMP_WAIT_POLICY=PASSIVE
mkdir -p "$DATA" "$MODELS"
log() { printf '\n== %s: %s\n' "$(date -u +%H:%M:%S)" "$*" >&2; }

# --- data ----------------------------------------------------------------------------------
gen_tracks() {  # DIR SEED COUNT ARGS...: procedural tracks, each also driven the other way round
  local dir=$1 seed=$2 count=$3; shift 3
  [[ -d $dir ]] && return 0
  log "tracks $dir"
  rm -rf "$dir.tmp" && mkdir -p "$dir.tmp"
  "$SP" track generate --seed "$seed" --count "$count" "$@" --out "$dir.tmp/gen"
  for f in "$dir".tmp/gen-*.yaml; do "$SP" track reverse "$f" --out "${f%.yaml}_rev.yaml"; done
  mv "$dir.tmp" "$dir"
}
gen_tracks "$DATA/tracks" 1 12
record() {  # OUT ARGS...: record into OUT unless it is there (written to OUT.tmp, then renamed)
  local out=$1; shift
  [[ -d $out ]] && return 0
  log "record $out"
  rm -rf "$out.tmp"
  "$SP" record "$@" --out "$out.tmp"
  mv "$out.tmp" "$out"
}
record "$DATA/train/generated" --track "$DATA/tracks" --laps 1 --seed 1000
record "$DATA/train/replica" --track assets/tracks/test_track.yaml --laps 10 --seed 1
record "$DATA/heldout/replica" --track assets/tracks/test_track.yaml --laps 6 --seed 202 --no-lateral-aug
record "$DATA/heldout/generated" --track assets/tracks/heldout/gen_9001.yaml assets/tracks/heldout/gen_9005.yaml \
  assets/tracks/heldout/gen_9009.yaml --laps 2 --seed 303 --no-lateral-aug

TRAIN=("$DATA"/train/generated/*/ "$DATA/train/replica")
HELDOUT=("$DATA/heldout/replica" "$DATA"/heldout/generated/*/)

# --- training --------------------------------------------------------------------------------
train_on() {  # DATA_ARRAY OUT ARGS...: train OUT on the datasets of the array named DATA_ARRAY
  local -n data=$1
  local out=$2; shift 2
  [[ -f $out.json ]] && return 0
  local resume=()
  [[ -f $out.last.state.json || -f $out.frames.last.state.json ]] && resume=(--resume)
  log "train $out ${resume[*]}"
  "$SP" train --data "${data[@]}" --threads "$THREADS" "${resume[@]}" "$@" --out "$out"
}
train() {  # OUT ARGS...: on TRAIN, validated on 3000 frames of its own drive sequences
  train_on TRAIN "$1" --val-frames 3000 --cache-mb 12000 "${@:2}"
}
train "$MODELS/speednet_vanilla" --arch vanilla --epochs 6 --patience 3
train "$MODELS/speednet_lstm" --arch lstm --init-from "$MODELS/speednet_vanilla"
train "$MODELS/speednet_head" --arch lstm_lp --init-from "$MODELS/speednet_vanilla"
train "$MODELS/speednet" --arch lstm_lp --e2e-from "$MODELS/speednet_head" --e2e-steps 600
train "$MODELS/lateralnet" --arch lateral --epochs 4 --patience 2

# --- offline scores (Table 1) ----------------------------------------------------------------
TRACKS=(assets/tracks/test_track.yaml assets/tracks/heldout/gen_9001.yaml assets/tracks/heldout/gen_9005.yaml
  assets/tracks/heldout/gen_9009.yaml)
[[ -f $MODELS/eval_lateral.json ]] || {
log "eval"
"$SP" eval --model "$MODELS/speednet_vanilla" "$MODELS/speednet_lstm" "$MODELS/speednet_head" "$MODELS/speednet" \
  --data "${HELDOUT[@]}" --track "${TRACKS[@]}" --threads "$THREADS" --json "$MODELS/eval.json" --out "$MODELS/eval"
"$SP" eval --model "$MODELS/lateralnet" --data "${HELDOUT[@]}" --track "${TRACKS[@]}" --threads "$THREADS" \
  --json "$MODELS/eval_lateral.json"
}

# --- DAgger round 1 ----------------------------------------------------------------------------
[[ ${ROUNDS:-2} -ge 1 ]] || exit 0  # ROUNDS=0: stop after round 0 (e.g. to drive it closed loop first)
R1=$MODELS/round1
mkdir -p "$R1"
ls "$DATA"/tracks/gen-???.yaml > "$DATA/tracks_forward.txt.tmp" && mv "$DATA/tracks_forward.txt.tmp" "$DATA/tracks_forward.txt"
dagger_data() {  # K SPEED LATERAL SEED: round K's on-policy data (SPEED and LATERAL drive), added to TRAIN
  local out=$DATA/dagger$1 nets=(--policy net --speed-model "$2" --lateral-model "$3")
  record "$out/generated" "${nets[@]}" --track "$DATA/tracks_forward.txt" --laps 1 --seed "$4" --no-lateral-aug
  record "$out/replica" "${nets[@]}" --track assets/tracks/test_track.yaml --laps 4 --seed $(($4 + 100)) \
    --no-lateral-aug
  TRAIN+=("$out"/generated/*/ "$out/replica")
}
dagger_data 1 "$MODELS/speednet" "$MODELS/lateralnet" 2000
# Round 1 goes on from round 0 on the aggregated data: SpeedNet end to end (trunk + LSTM),
# LateralNet one epoch at a lower learning rate.
train "$R1/speednet" --arch lstm_lp --e2e-from "$MODELS/speednet" --e2e-steps 600
train "$R1/lateralnet" --arch lateral --init-from "$MODELS/lateralnet" --epochs 1 --lr 3e-4
[[ -f $R1/eval_lateral.json ]] || {
log "eval round 1"
"$SP" eval --model "$MODELS/speednet_vanilla" "$MODELS/speednet_lstm" "$MODELS/speednet_head" "$MODELS/speednet" \
  "$R1/speednet" \
  --data "${HELDOUT[@]}" --track "${TRACKS[@]}" --threads "$THREADS" --json "$R1/eval.json" --out "$R1/eval"
"$SP" eval --model "$R1/lateralnet" --data "${HELDOUT[@]}" --track "${TRACKS[@]}" --threads "$THREADS" \
  --json "$R1/eval_lateral.json"
}

# --- DAgger round 2 (SpeedNet) -------------------------------------------------------------------
[[ ${ROUNDS:-2} -ge 2 ]] || exit 0
R2=$MODELS/round2
mkdir -p "$R2"
dagger_data 2 "$R1/speednet" "$R1/lateralnet" 3000
train "$R2/speednet" --arch lstm_lp --e2e-from "$R1/speednet" --e2e-steps 600

# LateralNet round 2, for lanes of every width: from scratch (round 0's recipe) on the expert data,
# 36 + 24 width-varied procedural tracks (each both ways round, 1 lap) and round 2's on-policy
# data, validated on tracks no training uses (4 m and width-varied, train --val-data).
gen_tracks "$DATA/tracks_w" 101 12 --lane-width 3 5
gen_tracks "$DATA/tracks_w2" 201 18 --lane-width 2.8 5.6
record "$DATA/train_w" --track "$DATA/tracks_w" --laps 1 --seed 1100
record "$DATA/train_w2" --track "$DATA/tracks_w2" --laps 1 --seed 1200
if [[ ! -d $DATA/valtracks ]]; then  # validation tracks: seeds 501-506, 4 m and 3-5 m lanes, driven one way
  mkdir -p "$DATA/valtracks.tmp/w4" "$DATA/valtracks.tmp/w"
  "$SP" track generate --seed 501 --count 6 --out "$DATA/valtracks.tmp/w4/val"
  "$SP" track generate --seed 501 --count 6 --lane-width 3 5 --out "$DATA/valtracks.tmp/w/val"
  mv "$DATA/valtracks.tmp" "$DATA/valtracks"
fi
record "$DATA/val/generated" --track "$DATA/valtracks/w4" --laps 1 --seed 505 --no-lateral-aug
record "$DATA/val/replica" --track assets/tracks/test_track.yaml --laps 2 --seed 77 --no-lateral-aug
record "$DATA/val_w" --track "$DATA/valtracks/w" --laps 1 --seed 505 --no-lateral-aug
LATERAL_TRAIN=("$DATA"/train/generated/*/ "$DATA/train/replica" "$DATA/train_w" "$DATA/train_w2"
  "$DATA"/dagger2/generated/*/ "$DATA/dagger2/replica")
train_on LATERAL_TRAIN "$R2/lateralnet" --val-data "$DATA/val" "$DATA/val_w" --val-frames 0 --cache-mb 8000 \
  --arch lateral --epochs 3 --patience 2
[[ -f $R2/eval.json ]] || {
log "eval round 2"
"$SP" eval --model "$R1/speednet" "$R2/speednet" \
  --data "${HELDOUT[@]}" --track "${TRACKS[@]}" --threads "$THREADS" --json "$R2/eval.json" --out "$R2/eval"
"$SP" eval --model "$R1/lateralnet" "$R2/lateralnet" --data "${HELDOUT[@]}" --track "${TRACKS[@]}" \
  --threads "$THREADS" --json "$R2/eval_lateral.json"
}

# LateralNet round 3, for steeper chicanes: round 2 fine-tuned one epoch (round 1's recipe) on
# everything round 2 saw plus 16 procedural tracks with chicanes outside the default range (shifts
# 2.5-4.8 m over tapers of 8-12 m, lengthened until the lane turns no tighter than 5 m), each both
# ways round, 1 lap; validated on 4 m, width-varied and steeper-chicane tracks no training uses.
gen_tracks "$DATA/tracks_c" 301 16 --lane-width 3 5 --chicane-shift 2.5 4.8 --chicane-ramp 8 12
record "$DATA/train_c" --track "$DATA/tracks_c" --laps 1 --seed 1300
if [[ ! -d $DATA/valtracks_c ]]; then  # seeds 511-516, driven one way
  rm -rf "$DATA/valtracks_c.tmp" && mkdir -p "$DATA/valtracks_c.tmp"
  "$SP" track generate --seed 511 --count 6 --lane-width 3 5 --chicane-shift 2.5 4.8 --chicane-ramp 8 12 \
    --out "$DATA/valtracks_c.tmp/val"
  mv "$DATA/valtracks_c.tmp" "$DATA/valtracks_c"
fi
record "$DATA/val_c" --track "$DATA/valtracks_c" --laps 1 --seed 515 --no-lateral-aug
LATERAL_TRAIN+=("$DATA/train_c")
train_on LATERAL_TRAIN "$R2/lateralnet_r3" --val-data "$DATA/val" "$DATA/val_w" "$DATA/val_c" --val-frames 0 \
  --cache-mb 2000 --arch lateral --init-from "$R2/lateralnet" --epochs 1 --lr 3e-4
[[ -f $R2/eval_lateral_r3.json ]] || {
log "eval LateralNet round 3"
"$SP" eval --model "$R2/lateralnet" "$R2/lateralnet_r3" --data "${HELDOUT[@]}" --track "${TRACKS[@]}" \
  --threads "$THREADS" --json "$R2/eval_lateral_r3.json"
}

# SpeedNet round 3, for lanes of every width: DAgger round 3's data (round 2's SpeedNet and
# round 1's LateralNet drive the training tracks), then round 2 goes on 600 end-to-end steps on
# the expert data, rounds 2 and 3 of on-policy data and both width-varied sets, validated on the 4 m
# and width-varied validation sets (round 1's on-policy data is not in it: it was not on the
# machine that trained the shipped model).
SPEED_R3=("$DATA"/train/generated/*/ "$DATA/train/replica" "$DATA"/dagger2/generated/*/ "$DATA/dagger2/replica")
dagger_data 3 "$R2/speednet" "$R1/lateralnet" 4000
SPEED_R3+=("$DATA"/dagger3/generated/*/ "$DATA/dagger3/replica" "$DATA/train_w" "$DATA/train_w2")
R3=$MODELS/round3
mkdir -p "$R3"
train_on SPEED_R3 "$R3/speednet" --val-data "$DATA/val" "$DATA/val_w" --val-frames 0 --cache-mb 6000 \
  --arch lstm_lp --e2e-from "$R2/speednet" --e2e-steps 600
[[ -f $R3/eval.json ]] || {
log "eval SpeedNet round 3"
"$SP" eval --model "$R2/speednet" "$R3/speednet" --data "${HELDOUT[@]}" --track "${TRACKS[@]}" \
  --threads "$THREADS" --json "$R3/eval.json" --out "$R3/eval"
}
