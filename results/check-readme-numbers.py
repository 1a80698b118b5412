#!/usr/bin/env python3
"""Check the evaluation numbers written by hand in the READMEs against the JSON they come from.

Usage: results/check-readme-numbers.py [REPO_ROOT]

Read: Table IV in README.md, the SE-MDP rows of assets/policies/README.md, the rows of
results/ENV-semdp-*/README.md that name this policy, another seed or the paper, the kept-actor
loop tables of results/*-follower-*/README.md, and the paired rows of two runs' checkpoint
sweeps in a results README paragraph that names its `compare_*_checkpoints.json` (`semdp
compare-evals` of the two sweeps). Their numbers are typed from `semdp eval` JSON files in
results/NAME/: eval_lidar.json (Table IV's 100 episodes), eval_lidar_500.json,
eval_fixed_lambda.json, eval_truth.json (w/ gt), loop_*.json (a follower in the loop), and from
results/paper.csv for the paper. Each number must be its source rounded to the decimals written.
Means over seeds are recomputed from the seeds' files (spread: the population standard deviation
of the seeds' means, as results/table4.csv gives it). In Table IV every decimal must be one that
was checked, so that text the patterns do not read fails.

Exit 0 when all match, 1 when one does not (each mismatch on its own line), 2 on bad input.
"""
import csv
import io
import json
import math
import os
import re
import statistics
import sys

sys.dont_write_bytecode = True  # no __pycache__ in results/
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_io import die, read_text  # noqa: E402

N = r"(-?\d+\.\d+)"  # a number as the READMEs write it: always with decimals
PCT = r"(\d+)%"


class Checker:
    def __init__(self, root):
        self.root = root
        self.errors = []
        self.checked = 0
        self.cache = {}
        self.paper = {}
        paper_csv = read_text(os.path.join(root, "results", "paper.csv"))
        for row in csv.DictReader(io.StringIO(paper_csv)):
            try:
                self.paper[row["env"]] = row
                float(row["semdp_reward"]), float(row["semdp_cost"])
            except (KeyError, TypeError, ValueError):
                die(f"results/paper.csv: a row without env, semdp_reward, semdp_cost: {row}")

    def source(self, name, file):
        """The JSON results/NAME/FILE, or None (reported) when it is missing."""
        path = os.path.join("results", name, file)
        if path not in self.cache:
            full = os.path.join(self.root, path)
            if not os.path.lexists(full):  # a number without its source: a mismatch, not bad input
                self.cache[path] = None
            else:
                try:
                    self.cache[path] = json.loads(read_text(full))
                except ValueError as e:
                    die(f"cannot read {path}: {e}")
                if not isinstance(self.cache[path], dict):
                    die(f"{path} is not a JSON object")
        return self.cache[path], path

    def number(self, where, what, text, value, src):
        """TEXT (as written) must be VALUE rounded to TEXT's own number of decimals."""
        self.checked += 1
        decimals = len(text.split(".")[1]) if "." in text else 0
        if not isinstance(value, (int, float)) or not math.isfinite(value):
            self.errors.append(f"{where}: {what} {text} has no value in {src}")
        elif abs(float(text) - value) > 0.5 * 10**-decimals + 1e-9:
            self.errors.append(f"{where}: {what} is {text}, but {src} gives {value:.4f}")

    def percent(self, where, what, text, fraction, src):
        self.checked += 1
        if not isinstance(fraction, (int, float)):
            self.errors.append(f"{where}: {what} {text}% has no value in {src}")
        elif abs(int(text) - 100 * fraction) > 0.5 + 1e-9:
            self.errors.append(f"{where}: {what} is {text}%, but {src} gives {100 * fraction:.1f}%")

    def count(self, where, what, text, value, src):
        self.checked += 1
        if not isinstance(value, int):
            self.errors.append(f"{where}: {what} {text} has no value in {src}")
        elif int(text.replace(",", "")) != value:
            self.errors.append(f"{where}: {what} is {text}, but {src} gives {value}")

    def evaluation(self, where, name, file, reward=None, std=None, cost=None, cost_std=None,
                   goal=None, se=None, flipped=None):
        """Each given text against one evaluation JSON; a missing JSON is an error."""
        data, src = self.source(name, file)
        if data is None:
            self.checked += 1
            self.errors.append(f"{where}: numbers of {name} given, but {src} does not exist")
            return
        for text, key, what in ((reward, "reward_mean", "reward"), (std, "reward_std", "reward std"),
                                (cost, "cost_mean", "cost"), (cost_std, "cost_std", "cost std"),
                                (se, "reward_se", "reward standard error")):
            if text is not None:
                self.number(where, f"{name} {what}", text, data.get(key), src)
        if goal is not None:
            self.percent(where, f"{name} goal rate", goal, data.get("success_rate"), src)
        if flipped is not None:
            self.count(where, f"{name} flipped episodes", flipped, data.get("flipped_episodes"), src)

    def paper_numbers(self, where, env, reward, cost):
        row = self.paper.get(env)
        if row is None:
            self.checked += 1
            self.errors.append(f"{where}: {env} is not in results/paper.csv")
            return
        self.number(where, f"the paper's {env} reward", reward, float(row["semdp_reward"]),
                    "results/paper.csv")
        self.number(where, f"the paper's {env} cost", cost, float(row["semdp_cost"]),
                    "results/paper.csv")

    def seed_mean(self, where, name_of, first, last, file, mean, spread=None):
        rewards = []
        for k in range(int(first), int(last) + 1):
            data, src = self.source(name_of(k), file)
            if data is None:
                self.checked += 1
                self.errors.append(f"{where}: mean over seeds needs {src}, which does not exist")
                return
            if not isinstance(data.get("reward_mean"), (int, float)):
                die(f"{src} has no reward_mean")
            rewards.append(data["reward_mean"])
        m = statistics.mean(rewards)
        what = f"mean of seeds {first}-{last} ({file})"
        self.number(where, what, mean, m, f"the seeds' {file}")
        if spread is not None:
            self.number(where, f"spread of seeds {first}-{last}", spread,
                        statistics.pstdev(rewards), f"the seeds' {file}")


# A policy's name: ENV-semdp-[VARIANT-]9M-seedK, the variant saying how it was trained beside
# the paper's recipe ("push-": on a follower trained in the Push arena; "push-flipnotterm-": also
# with --flip-not-terminal).
POLICY = r"([A-Za-z]+\d)-semdp-((?:[a-z]+-)*)9M-seed(\d+)"
# How a Table IV row's label names its policies: "(`ENV-semdp-[VARIANT-]9M-seedK.bin`)".
ROW_POLICIES = r"\(`([A-Za-z]+\d)-semdp-((?:[a-z]+-)*)9M-seedK\.bin`\)"


def policy_namer(env, variant):
    return lambda k: f"{env}-semdp-{variant}9M-seed{k}"


def check_table_iv(c, path):
    """README.md: the Table IV table, one row per environment and variant (its label names the
    policies), seeds separated by '; seed K:'."""
    lines = read_text(path).split("\n")
    try:
        start = lines.index("| environment | semdp | paper, Table IV SEMDP |")
    except ValueError:
        die(f"{path} has no Table IV header")
    rows = 0
    for i in range(start + 2, len(lines)):
        if not lines[i].startswith("|"):
            break
        where = f"{os.path.relpath(path, c.root)}:{i + 1}"
        cells = [x.strip() for x in lines[i].strip("|").split("|")]
        env = re.split(r"[ ,]", cells[0])[0]
        # The row names its policies ENV-semdp-[VARIANT-]9M-seedK.bin: one rule for every variant.
        named = re.search(ROW_POLICIES, cells[0])
        if not named or named[1] != env:
            c.errors.append(f"{where}: the label '{cells[0]}' names no {env} policies "
                            f"(`{env}-semdp-[VARIANT-]9M-seedK.bin`)")
            continue
        name_of = policy_namer(env, named[2])
        rows += 1
        m = re.fullmatch(N + " / " + N, cells[2])
        if not m:
            c.errors.append(f"{where}: the paper's cell '{cells[2]}' is not 'REWARD / COST'")
        else:
            c.paper_numbers(where, env, *m.groups())
        seed = 0
        for part in re.split(r"; (?=seed \d+:|mean of seeds|500 episodes:)", cells[1]):
            used = []  # the matches whose numbers were checked
            if part.startswith("reward"):
                m = re.match(r"reward " + N + r" \+- " + N + ", cost " + N, part)
                g = re.search(r"goal in " + PCT, part)
                f = re.search(r"(\d+) of the 100 episodes end early with the Ant flipped", part)
                if not m:
                    c.errors.append(f"{where}: seed 0's part does not start 'reward A +- B, cost C'")
                    continue
                c.evaluation(where, name_of(0), "eval_lidar.json", reward=m[1], std=m[2], cost=m[3],
                             goal=g[1] if g else None, flipped=f[1] if f else None)
                used.append(m)
            elif part.startswith("500 episodes:"):
                m = re.match(r"500 episodes: " + N + r" \+- " + N + " / " + N, part)
                if m:
                    c.evaluation(where, name_of(seed), "eval_lidar_500.json", reward=m[1], std=m[2],
                                 cost=m[3])
                    used.append(m)
                else:
                    c.errors.append(f"{where}: '{part[:40]}' is not '500 episodes: A +- B / C'")
            elif part.startswith("seed "):
                m = re.match(r"seed (\d+): " + N + r" \+- " + N + " / " + N, part)
                if not m:
                    c.errors.append(f"{where}: '{part[:40]}' is not 'seed K: A +- B / C'")
                    continue
                seed = int(m[1])
                g = re.search(r"goal in " + PCT, part)
                c.evaluation(where, name_of(seed), "eval_lidar.json", reward=m[2], std=m[3],
                             cost=m[4], goal=g[1] if g else None)
                used.append(m)
                m5 = re.search(r"500 episodes " + N + " / " + N, part)
                if m5:
                    c.evaluation(where, name_of(seed), "eval_lidar_500.json", reward=m5[1],
                                 cost=m5[2])
                    used.append(m5)
            elif part.startswith("mean of seeds"):
                m = re.match(r"mean of seeds (\d+)-(\d+): " + N + r", seed-to-seed spread[^0-9]*"
                             + N, part)
                if not m:
                    c.errors.append(f"{where}: '{part[:40]}' is not 'mean of seeds A-B: M, "
                                    "seed-to-seed spread S'")
                    continue
                c.seed_mean(where, name_of, m[1], m[2], "eval_lidar.json", m[3], m[4])
                used.append(m)
                m5 = re.search(r"\(500 episodes: " + N + r"\)", part)
                if m5:
                    c.seed_mean(where, name_of, m[1], m[2], "eval_lidar_500.json", m5[1])
                    used.append(m5)
            else:
                c.errors.append(f"{where}: a part this check does not read: '{part[:40]}'")
            # Every decimal in the cell must be one that was checked: text the patterns above do
            # not read (a new kind of number, a typo in a label) fails instead of passing unread.
            spans = [u.span(g) for u in used for g in range(1, u.re.groups + 1) if u[g] is not None]
            for x in re.finditer(N, part):
                if not any(a <= x.start() < b for a, b in spans):
                    c.errors.append(f"{where}: {x[0]} in '{part[:40]}...' is not checked")
    if rows == 0:
        die(f"{path}'s Table IV has no rows")


def check_policies(c, path):
    """assets/policies/README.md: the result cell of each ENV-semdp-*.bin row."""
    for i, line in enumerate(read_text(path).split("\n")):
        m = re.match(r"\| `(" + POLICY + r")\.bin` \|", line)
        if not m:
            continue
        where = f"{os.path.relpath(path, c.root)}:{i + 1}"
        name, env, variant = m[1], m[2], m[3]
        cell = line.strip().strip("|").split("|")[-1]
        r = re.search(r"reward " + N + r" \+- " + N + ", cost " + N + r" \+- " + N + ", a goal in "
                      + PCT, cell)
        f = re.search(r"(\d+) of the 100 ended early by a flip", cell)
        if not r:
            c.errors.append(f"{where}: no 'reward A +- B, cost C +- D, a goal in N%'")
            continue
        c.evaluation(where, name, "eval_lidar.json", reward=r[1], std=r[2], cost=r[3],
                     cost_std=r[4], goal=r[5], flipped=f[1] if f else None)
        p = re.search(r"(?:the paper's Table IV:|the paper's) " + N + " / " + N, cell)
        if p:
            c.paper_numbers(where, env, p[1], p[2])
            short = re.search(r"the paper's Table IV: " + N + " / " + N + r" \(" + N + " short", cell)
            if short:
                data, src = c.source(name, "eval_lidar.json")
                if data is not None and isinstance(data.get("reward_mean"), (int, float)):
                    c.number(where, f"{name} shortfall", short[3],
                             float(c.paper[env]["semdp_reward"]) - data["reward_mean"], src)
        g = re.search(r"w/ gt " + N + " / " + N, cell)
        if g:
            c.evaluation(where, name, "eval_truth.json", reward=g[1], cost=g[2])
        s = re.search(r"single lambda round " + N + " / " + N, cell)
        if s:
            c.evaluation(where, name, "eval_fixed_lambda.json", reward=s[1], cost=s[2])
        five = re.search(r"500 episodes " + N + r"(?: \+- " + N + ")? / " + N, cell)
        if five:
            c.evaluation(where, name, "eval_lidar_500.json", reward=five[1], std=five[2],
                         cost=five[3])
        mean = re.search(r"mean of seeds (\d+)-(\d+)(?: on this follower)?:? " + N
                         + r"(?:, spread " + N + ")?", cell)
        if mean:
            c.seed_mean(where, policy_namer(env, variant), mean[1], mean[2], "eval_lidar.json",
                        mean[3], mean[4])


def check_results_readmes(c):
    """results/NAME/README.md: the rows that name this policy, its seeds or the paper."""
    base = os.path.join(c.root, "results")
    for name in sorted(os.listdir(base)):
        path = os.path.join(base, name, "README.md")
        m = re.fullmatch(POLICY, name)
        if not m or not os.path.isfile(path):
            continue
        env, variant = m[1], m[2]
        for i, line in enumerate(read_text(path).split("\n")):
            cells = [x.strip() for x in line.strip().strip("|").split("|")]
            if not line.startswith("|") or len(cells) != 3:
                continue
            where = f"{os.path.relpath(path, c.root)}:{i + 1}"
            label, rew, cost = cells
            several = re.fullmatch(r"seeds ([\d /]+) on this follower, 500 episodes", label)
            if several:
                seeds = several[1].split(" / ")
                rewards, costs = rew.split(" / "), cost.split(" / ")
                if not len(seeds) == len(rewards) == len(costs):
                    c.errors.append(f"{where}: {len(seeds)} seeds but {len(rewards)} rewards, "
                                    f"{len(costs)} costs")
                    continue
                for k, r, co in zip(seeds, rewards, costs):
                    c.evaluation(where, policy_namer(env, variant)(k), "eval_lidar_500.json", r,
                                 cost=co)
                continue
            r = re.fullmatch(N + r"(?: \+- " + N + r")?(?: \(standard error " + N + r"\))?", rew)
            if not r or not re.fullmatch(N, cost):
                continue
            goal = re.search(r"a goal in " + PCT, label)
            goal = goal[1] if goal else None
            if label.startswith("this policy, Table IV's 100 episodes"):
                c.evaluation(where, name, "eval_lidar.json", r[1], r[2], cost, goal=goal, se=r[3])
            elif label.startswith("this policy, 500 episodes"):
                c.evaluation(where, name, "eval_lidar_500.json", r[1], r[2], cost, goal=goal,
                             se=r[3])
            elif label.startswith("this policy, the training's single lambda round"):
                c.evaluation(where, name, "eval_fixed_lambda.json", r[1], r[2], cost, goal=goal)
            elif label == "the same, first 100 episodes (Table IV's)":
                c.evaluation(where, name, "eval_lidar.json", r[1], r[2], cost, goal=goal, se=r[3])
            elif label == "the paper's Table IV SEMDP":
                c.paper_numbers(where, env, r[1], cost)
            else:
                s = re.fullmatch(r"(?:seed (\d+) on (this follower|the shipped Car follower)"
                                 r"|shipped seed (\d+) \((?:Car|Ant) follower\)), (100|500) episodes"
                                 r"(?: \(a goal in \d+%\))?", label)
                if s:
                    k = s[1] if s[1] is not None else s[3]
                    other = policy_namer(env, variant if s[2] == "this follower" else "")(k)
                    file = "eval_lidar.json" if s[4] == "100" else "eval_lidar_500.json"
                    c.evaluation(where, other, file, r[1], r[2], cost, goal=goal)


def check_follower_readmes(c):
    """results/*-follower-*/README.md: the kept actors' loop table, each row from its two JSONs
    (results/eval-followers.sh writes them): scripted AntGoal1, and AntPush1 under the shipped
    policy."""
    base = os.path.join(c.root, "results")
    row = re.compile(r"\| `(actor_\d+)` \| " + N + r" \+- " + N + r", (\d+) \| " + N + r" \+- " + N
                     + ", " + N + r", (\d+) \|")
    for name in sorted(os.listdir(base)):
        path = os.path.join(base, name, "README.md")
        if "-follower-" not in name or not os.path.isfile(path):
            continue
        for i, line in enumerate(read_text(path).split("\n")):
            m = row.match(line)
            if not m:
                continue
            where = f"{os.path.relpath(path, c.root)}:{i + 1}"
            actor = m[1]
            for file, (reward, se, cost, flips) in (
                    (f"loop_antgoal1_scripted_{actor}.json", (m[2], m[3], None, m[4])),
                    (f"loop_antpush1_shipped_policy_{actor}.json", (m[5], m[6], m[7], m[8]))):
                c.evaluation(where, name, file, reward=reward, se=se, cost=cost, flipped=flips)


def check_paired_checkpoints(c):
    """results/*/README.md: a paragraph that names a `compare_*_checkpoints.json` (`semdp
    compare-evals` of two checkpoint sweeps) gives its rows as "D +- SE at XM", optionally
    followed by "(B against A)", "(B against A; cost C against C)" or that with "; N flips
    against M" (or "N of the 100 episodes ended by a flip against M") before the ")": the paired
    reward difference, its standard error, the two means, costs and flipped episodes of the row
    whose interval starts at X million env steps."""
    base = os.path.join(c.root, "results")
    named = re.compile(r"`(compare_[\w-]+_checkpoints\.json)`")
    flips = r"(\d+) (?:flips|of the 100 episodes ended by a flip) against (\d+)"
    row = re.compile(N + r" \+- " + N + r" at (\d+(?:\.\d+)?)M(?: \(" + N + " against " + N
                     + r"(?:; cost " + N + " against " + N + r")?(?:; " + flips + r")?\))?")
    for name in sorted(os.listdir(base)):
        path = os.path.join(base, name, "README.md")
        if not os.path.isfile(path):
            continue
        line = 1
        for block in read_text(path).split("\n\n"):
            where = f"{os.path.relpath(path, c.root)}:{line}"
            line += block.count("\n") + 2
            files = set(named.findall(block))
            if not files:
                continue
            if len(files) > 1:
                c.errors.append(f"{where}: a paragraph names {len(files)} checkpoint comparisons")
                continue
            file = files.pop()
            data, src = c.source(name, file)
            if data is None:
                c.checked += 1
                c.errors.append(f"{where}: paired checkpoint rows given, but {src} does not exist")
                continue
            rows = {r.get("interval_start"): r for r in data.get("rows", [])
                    if isinstance(r, dict)}
            for m in row.finditer(" ".join(block.split())):
                start = round(float(m[3]) * 1e6)
                r = rows.get(start)
                if r is None:
                    c.checked += 1
                    c.errors.append(f"{where}: {src} has no row at {m[3]}M")
                    continue
                d = r.get("reward_difference", {})
                c.number(where, f"paired reward difference at {m[3]}M", m[1], d.get("mean"), src)
                c.number(where, f"its standard error at {m[3]}M", m[2], d.get("se"), src)
                # Each optional "B against A" pair: its first group, what it is, its JSON key.
                for g, what, key, check in ((4, "reward", "reward", c.number),
                                            (6, "cost", "cost", c.number),
                                            (8, "flipped episodes", "flipped", c.count)):
                    if m[g] is not None:
                        check(where, f"B's {what} at {m[3]}M", m[g], r.get(key + "_b"), src)
                        check(where, f"A's {what} at {m[3]}M", m[g + 1], r.get(key + "_a"), src)


def main(argv):
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        print("usage: results/check-readme-numbers.py [REPO_ROOT]", file=sys.stderr)
        return 2
    root = argv[1] if len(argv) == 2 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    c = Checker(root)
    check_table_iv(c, os.path.join(root, "README.md"))
    after_readme = c.checked
    check_policies(c, os.path.join(root, "assets", "policies", "README.md"))
    after_policies = c.checked
    check_results_readmes(c)
    after_results = c.checked
    check_follower_readmes(c)
    after_followers = c.checked
    check_paired_checkpoints(c)
    counts = (after_readme, after_policies - after_readme, after_results - after_policies,
              after_followers - after_results, c.checked - after_followers)
    # A pattern that stopped matching would check nothing and pass: refuse that.
    for what, n in zip(("README.md's Table IV", "assets/policies/README.md",
                        "results/*-semdp-*/README.md", "results/*-follower-*/README.md",
                        "the paired checkpoint paragraphs of results/*/README.md"), counts):
        if n == 0:
            c.errors.append(f"no number checked in {what}: has its format changed?")
    for e in c.errors:
        print(e)
    print(f"checked {c.checked} numbers (Table IV {counts[0]}, policies {counts[1]}, results "
          f"READMEs {counts[2]}, follower READMEs {counts[3]}, paired checkpoint rows "
          f"{counts[4]}): {len(c.errors)} mismatch{'es' if len(c.errors) != 1 else ''}")
    return 1 if c.errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
