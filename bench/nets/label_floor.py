#!/usr/bin/python3
"""What a position-only speed predictor can reach on a dataset (docs/results.md, "What limits it").

For every drive frame, predict its label_speed_mps by the mean label of all drive frames of the
same dataset in the same 2 m bin of arc length s (an oracle that knows exactly where it is on the
track and nothing else: not the driver style, not what happened before). Prints that predictor's
speed MAE in kph over all frames and over the frames away from stops (no stop cause, stop
distance unknown or >= 40 m), and the mean spread between driver styles per bin.

    bench/nets/label_floor.py DATASET_DIR...
"""
import collections
import csv
import glob
import json
import statistics
import sys


def main():
    for root in sys.argv[1:]:
        rows = []
        for sd in sorted(glob.glob(root + "/seq_*")):
            meta = json.load(open(sd + "/sequence.json"))
            if meta.get("kind", "drive") != "drive":
                continue
            for r in csv.DictReader(open(sd + "/labels.csv")):
                away = not r["stop_cause"] and not (0 <= float(r["stop_dist_m"]) < 40)
                rows.append((int(float(r["s_m"]) // 2), meta.get("style", ""), float(r["label_speed_mps"]), away))
        by_bin = collections.defaultdict(list)
        by_style = collections.defaultdict(lambda: collections.defaultdict(list))
        for b, style, v, away in rows:
            by_bin[b].append(v)
            if away:
                by_style[b][style].append(v)
        mean = {b: statistics.mean(v) for b, v in by_bin.items()}
        err_all = [abs(v - mean[b]) for b, _, v, _ in rows]
        err_away = [abs(v - mean[b]) for b, _, v, away in rows if away]
        spread = [max(m) - min(m) for m in ([statistics.mean(v) for v in d.values() if len(v) > 5] for d in by_style.values())
                  if len(m) >= 2]
        print(f"{root}: {len(rows)} drive frames; position-only predictor speed MAE "
              f"{3.6 * statistics.mean(err_all):.2f} kph (all), {3.6 * statistics.mean(err_away):.2f} kph "
              f"(away from stops, {len(err_away)} frames); style spread per 2 m bin "
              f"{3.6 * statistics.mean(spread) if spread else float('nan'):.2f} kph")


if __name__ == "__main__":
    main()
