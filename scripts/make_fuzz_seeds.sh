#!/bin/sh
# Makes the fuzzers' seed corpora, tests/data/seeds/FORMAT, from the CMU BVH files Debian ships
# (/usr/share/assimp/models/BVH) with the product's own commands and writers. Run it again when a
# format changes; each file stays small (a few kB, the cache 30 kB) so fuzzing starts fast.
#   scripts/make_fuzz_seeds.sh CLI WRITE_SEEDS
# CLI is a built kinesphere-cli; WRITE_SEEDS the write_seeds program of a fuzz build
# (tests/fuzz/write_seeds.cpp: plans with encode_plan, short tones with write_audio_file).
set -eu
cli="$1"
write_seeds="$2"
cd "$(dirname "$0")/.."
seeds=tests/data/seeds
cmu=/usr/share/assimp/models/BVH
find "$seeds" -mindepth 1 -maxdepth 1 -type d -exec rm -rf {} +  # keeps README.md
mkdir -p "$seeds/bvh" "$seeds/analysis_cache" "$seeds/project" "$seeds/joint_map" \
  "$seeds/label_rule" "$seeds/label_csv" "$seeds/label_distances"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# BVH: a few frames of a CMU clip as the product writes BVH, and the smallest good test file.
"$cli" convert "$cmu/01_01.bvh" -o "$seeds/bvh/01_01_frames.bvh" --frames 0:4
cp tests/data/good/two_joints.bvh "$seeds/bvh/"

# The analysis cache of the smallest CMU clip, and a project with a dance on it (its paths are
# absolute: the library lies outside the project's folder).
"$cli" analyze "$cmu/Boxing_Toes.bvh" -o "$work/lib.ksa" >/dev/null
cp "$work/lib.ksa" "$seeds/analysis_cache/boxing.ksa"
"$cli" synth "$work/lib.ksa" --transitions 3 --name solo --project "$work/p.json" >/dev/null
"$cli" synth "$work/lib.ksa" --transitions 2 --policy random --seed 5 --name duet \
  --project "$work/p.json" >/dev/null
cp "$work/p.json" "$seeds/project/two_dances.json"

# The desktop program's default label distances, which it ships.
cp assets/emotion_distances.csv "$seeds/label_distances/"

# Plans and audio, through the product's writers.
"$write_seeds" "$seeds"

# Joint maps and label rules are written by users; these follow the formats' documentation.
printf '{"l_hand": "LeftWrist", "r_hand": "RightWrist", "head": "Head"}\n' \
  >"$seeds/joint_map/wrists.json"
printf '^([0-9]+)_\n/data/cmu/01_01.bvh\n/data/cmu/02_03.bvh\nBoxing_Toes.bvh\n' \
  >"$seeds/label_rule/subject.txt"
printf 'dataset-1_[^_]+_([^_]+)_\ndataset-1_walk_happy_001.bvh\ndataset-1_run_sad_002.bvh\n' \
  >"$seeds/label_rule/style.txt"
printf 'file,label\n01_01.bvh,walk\n"05_02",run\n/library/dance/05_01.bvh,"jump, high"\n' \
  >"$seeds/label_csv/labels.csv"
ls -l "$seeds"/*
