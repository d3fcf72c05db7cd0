#!/usr/bin/python3
"""What a position-only speed predictor can reach on a dataset (docs/results.md, "What limits it").

For every drive frame, predict its label_speed_mps by the mean label of all drive frames of the
same dataset in the same 2 m bin of arc length s (an oracle that knows exactly where it is on the
track and nothing else: not the driver style, not what happened before). Prints that predictor's
speed MAE in kph over all frames and over the frames away from stops (no stop cause, stop
distance unknown or >= 40 m), and the mean spread between driver styles per bin.

Beside it, three predictors that know what the camera does not show directly (the label is the
speed 0.5 s later, so knowing the speed now is most of it): the measured speed now, the measured
speed plus 0.5 s of the measured acceleration, and the expert's planned target speed (what it
steers its speed towards, not what the car reaches in 0.5 s). The last line pools every dataset.

    bench/nets/label_floor.py DATASET_DIR...
"""
import collections
import csv
import glob
import json
import statistics
import sys


def main():
    pooled = collections.Counter()
    for root in sys.argv[1:]:
        rows = []
        known = collections.Counter()
        for sd in sorted(glob.glob(root + "/seq_*")):
            meta = json.load(open(sd + "/sequence.json"))
            if meta.get("kind", "drive") != "drive":
                continue
            for r in csv.DictReader(open(sd + "/labels.csv")):
                label, v, a = float(r["label_speed_mps"]), float(r["speed_mps"]), float(r["accel_mps2"])
                known.update({"frames": 1, "v": abs(v - label), "v+0.5a": abs(v + 0.5 * a - label),
                              "target": abs(float(r["target_speed_mps"]) - label)})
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
              f"(away from stops, {len(err_away)} frames); "
              + (f"style spread per 2 m bin {3.6 * statistics.mean(spread):.2f} kph" if spread else "one driver style"))
        print("  " + knowing(known))
        pooled.update(known)
    if len(sys.argv) > 2:
        print(f"all {len(sys.argv) - 1} datasets: " + knowing(pooled))


def knowing(c):
    n = max(c["frames"], 1)
    return (f"knowing the speed now {3.6 * c['v'] / n:.2f} kph, the speed and acceleration now "
            f"{3.6 * c['v+0.5a'] / n:.2f} kph, the expert's planned speed {3.6 * c['target'] / n:.2f} kph "
            f"({c['frames']} frames)")


if __name__ == "__main__":
    main()
