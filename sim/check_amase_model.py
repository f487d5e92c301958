#!/usr/bin/python3
"""How well the `amase` vehicle model predicts the aircraft of a log.

Reads a log.jsonl of `mtmr amase run` (or of `mtmr simulate` with orbit
motion) and, for every tick and every vehicle with a flight command, flies
OpenAMASE's KinematicFlight formulas (docs/simulation.md, "Vehicle model";
written again here from AMASE's source, independently of sim/world.cc) from
the state the log observed, with that command, up to the next tick, and
compares with the state observed there.  The log has no bank angle: it is
estimated from the heading rate of the previous tick.  The previous command
is flown for the first --lag-frames frames (default 1: AMASE applies a
command from its next frame; 15 models the bridge's tick latency,
docs/amase.md).

  /usr/bin/python3 sim/check_amase_model.py amase-run/log.jsonl
      [--min-speed 15] [--max-speed 40] [--max-bank-deg 45] [--lag-frames 1]

Prints the number of predictions and the median, 95th percentile and largest
position and heading errors.
"""
import argparse
import json
import math

G = 9.8                      # KinematicFlight g
ROLL_RATE = math.radians(60)  # maxBankRate
HEADING_GAIN = 8.0           # headingGain
MAX_ACCEL = 10.0             # MAX_ACCEL
FRAME = 1.0 / 30.0           # SimTimer FrameRate 30


def wrap(a):
    return math.remainder(a, 2.0 * math.pi)


def frame(state, command, dt, limits):
    x, y, h, u, b = state
    ch, cu = command
    min_speed, max_speed, max_bank = limits
    e = wrap(ch - h)
    target = max_bank * (1.0 - math.exp(-HEADING_GAIN * abs(e))) * ((e > 0) - (e < 0))
    b += max(-ROLL_RATE * dt, min(ROLL_RATE * dt, target - b))
    if b != 0.0 and u > 0.0:
        h = wrap(h + G * math.tan(b) / u * dt)
    du = max(-MAX_ACCEL, min(MAX_ACCEL, cu - u))
    x += u * dt * math.cos(h)
    y += u * dt * math.sin(h)
    return x, y, h, max(min_speed, min(max_speed, u + du * dt)), b


def flight(row):
    """The tick's flight commands: "flight" (older bridge logs: "commands")."""
    if "flight" in row:
        return row["flight"]
    commands = row.get("commands", {})
    return commands if isinstance(commands, dict) else {}


def quantile(values, q):
    return values[int(q * (len(values) - 1))]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("log")
    parser.add_argument("--min-speed", type=float, default=15.0)
    parser.add_argument("--max-speed", type=float, default=40.0)
    parser.add_argument("--max-bank-deg", type=float, default=45.0)
    parser.add_argument("--lag-frames", type=int, default=1)
    args = parser.parse_args()
    limits = (args.min_speed, args.max_speed, math.radians(args.max_bank_deg))
    with open(args.log) as f:
        rows = [json.loads(line) for line in f]
    position_errors, heading_errors = [], []
    for k in range(1, len(rows) - 1):
        before, now, after = rows[k - 1], rows[k], rows[k + 1]
        for vehicle, command in sorted(flight(now).items()):
            previous = flight(before).get(vehicle)
            if previous is None or vehicle not in after["positions"]:
                continue
            s0, s, s1 = (r["positions"][vehicle] for r in (before, now, after))
            turn_rate = wrap(s["heading"] - s0["heading"]) / (now["time"] - before["time"])
            state = (s["p"][0], s["p"][1], s["heading"], s["speed"],
                     math.atan(turn_rate * s["speed"] / G))
            dt = after["time"] - now["time"]
            frames = max(1, round(dt / FRAME))
            for i in range(frames):
                c = previous if i < args.lag_frames else command
                state = frame(state, (c["heading"], c["speed"]), dt / frames, limits)
            position_errors.append(math.hypot(state[0] - s1["p"][0], state[1] - s1["p"][1]))
            heading_errors.append(abs(wrap(state[2] - s1["heading"])))
    if not position_errors:
        raise SystemExit("no flight commands in " + args.log)
    position_errors.sort()
    heading_errors.sort()
    print("predictions %d; position error median %.2f m, 95%% %.2f m, max %.2f m; "
          "heading error median %.4f rad, 95%% %.4f rad, max %.4f rad" % (
              len(position_errors), quantile(position_errors, 0.5),
              quantile(position_errors, 0.95), position_errors[-1],
              quantile(heading_errors, 0.5), quantile(heading_errors, 0.95), heading_errors[-1]))


if __name__ == "__main__":
    main()
