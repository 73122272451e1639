"""Command-line interface of the HRRT safety library (console script ``hrrt``).

Every verb is one function decorated with :func:`verb`: the function receives its own
``argparse`` sub-parser, adds its arguments and returns the handler that runs it
(``handler(args) -> exit code``).  The verb's name is the function name with ``_``
replaced by ``-`` and its help text is the first line of the function's docstring.

Exit codes: 0 success, 1 missing dependency, 2 bad input (usage errors, invalid files
or values), 130 when interrupted.  Errors are reported as one line on stderr, without a traceback.
"""

from __future__ import annotations

import argparse
import sys
import textwrap
from pathlib import Path
from typing import Callable, Sequence

__all__ = ["build_parser", "main", "verb"]

PROG = "hrrt"
Handler = Callable[[argparse.Namespace], int]
Configure = Callable[[argparse.ArgumentParser], Handler]

_VERBS: list[Configure] = []


class CliError(ValueError):
    """Raise for bad command-line input; reported as one line with exit code 2."""


def verb(configure: Configure) -> Configure:
    """Register ``configure`` as a sub-command (see the module docstring)."""
    _VERBS.append(configure)
    return configure


def _progress(message: str) -> None:
    print(f"[{PROG}] {message}", file=sys.stderr, flush=True)


@verb
def train_rmaum(parser: argparse.ArgumentParser) -> Handler:
    """Train the risk mitigating action-utility model (RMAUM) of an environment.

    Generate the synthetic hazard-combination dataset from the environment's hazard
    knowledge, fit a multinomial logistic regression, evaluate it on held-out hazard
    combinations and write, for each environment ENV, into OUT:
      ENV.json            the model (JSON, loaded by hrrt.rmaum.RmaumModel.load)
      ENV.md              the model card (data, label rule, metrics, versions)
      ENV_confusion.png   the held-out confusion matrix

    Example: hrrt train-rmaum --env all --out models/rmaum --seed 0
    """
    from hrrt.knowledge import list_environments

    environments = list_environments()
    parser.add_argument(
        "--env", required=True, choices=[*environments, "all"], metavar="ENV",
        help=f"environment to train: {', '.join(environments)} or all",
    )
    parser.add_argument(
        "--out", required=True, type=Path, metavar="OUT",
        help="output directory (created if missing), e.g. models/rmaum",
    )
    parser.add_argument(
        "--seed", type=_non_negative_int, default=0,
        help="seed of data generation and train/test split (default: 0)",
    )
    parser.add_argument(
        "--perturbations", type=_non_negative_int, default=None, metavar="N",
        help="perturbed rows per hazard combination (default: the library's, 30)",
    )

    def run(args: argparse.Namespace) -> int:
        from hrrt.knowledge import load_environment
        from hrrt.rmaum import DEFAULT_PERTURBATIONS, model_card, save_confusion_png, train

        if args.out.exists() and not args.out.is_dir():
            raise CliError(f"--out {args.out}: exists and is not a directory")
        names = environments if args.env == "all" else [args.env]
        perturbations = (DEFAULT_PERTURBATIONS if args.perturbations is None
                         else args.perturbations)
        for i, name in enumerate(names, start=1):
            _progress(f"[{i}/{len(names)}] {name}: loading knowledge")
            knowledge = load_environment(name)
            model, metrics = train(knowledge, seed=args.seed,
                                   perturbations_per_combo=perturbations,
                                   progress=lambda msg, i=i: _progress(
                                       f"[{i}/{len(names)}] {msg}"))
            out_dir = args.out
            model_path = model.to_json(out_dir / f"{name}.json")
            png_path = save_confusion_png(model, metrics, out_dir / f"{name}_confusion.png")
            command = f"hrrt train-rmaum --env {name} --out {args.out} --seed {args.seed}"
            if args.perturbations is not None:
                command += f" --perturbations {args.perturbations}"
            card = model_card(model, metrics, confusion_png=png_path.name, command=command)
            card_path = out_dir / f"{name}.md"
            card_path.write_text(card, encoding="utf-8")
            _progress(f"[{i}/{len(names)}] {name}: wrote {model_path}, {card_path}, {png_path}")
            print(f"{name}: held-out accuracy {metrics['accuracy']:.4f} "
                  f"({metrics['n_test_rows']} rows, {metrics['n_test_combos']} unseen "
                  f"combinations), train accuracy {metrics['train_accuracy']:.4f}, "
                  f"Brier {metrics['brier_score']:.4f}, classes {len(model.classes)}, "
                  f"model {model_path}")
        return 0

    return run


@verb
def levels(parser: argparse.ArgumentParser) -> Handler:
    """Print the HRRT2 possibilities and HRRT3 assumptions of a model (Markdown).

    HRRT2 enumerates the possibilities (s, a, s') from the model's initial states (at
    most --bound states) and each action as a partial-state transition; it flags
    possibilities that enter unsafe states and actions that never apply.  HRRT3 lists the
    assumptions w_pre = ({s}, a) and w_post = (a, {s}) of every action and flags
    unsatisfiable preconditions, unused postconditions and unchecked safety-relevant
    changes.  The findings that would prompt HRRT4 questions end the output.

    Example: hrrt levels --model models/hrrt/lunar_habitat/M0.yaml
    """
    parser.add_argument("--model", required=True, type=Path, metavar="MODEL",
                        help="model file (YAML, format hrrt-model/1)")
    parser.add_argument("--bound", type=_positive_int, default=None, metavar="N",
                        help="most states HRRT2 explores (default: 100000)")

    def run(args: argparse.Namespace) -> int:
        from hrrt.levels import DEFAULT_BOUND, findings, hrrt2, hrrt2_report, hrrt3, hrrt3_report
        from hrrt.model import load_model

        model = load_model(args.model)
        level2 = hrrt2(model, args.bound or DEFAULT_BOUND)
        level3 = hrrt3(model, level2)
        print(hrrt2_report(model, level2))
        print(hrrt3_report(model, level3))
        found = findings(model, level2, level3)
        print(f"# Findings ({len(found)})\n")
        for f in found:
            print(f"- [HRRT{f.level} {f.kind}] {f.summary}")
        return 0

    return run


def _seconds(positive: bool):
    """An argparse type: a finite number of seconds, > 0 if ``positive`` else >= 0."""
    what = "positive" if positive else "non-negative"

    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            value = -1.0
        if not 0 <= value < float("inf") or (positive and value == 0):  # NaN fails too
            raise argparse.ArgumentTypeError(f"expected a {what} number of seconds, "
                                             f"got {text!r}")
        return value
    return parse


_LLM_OPTIONS = ("llm_timeout", "llm_retries", "llm_backoff", "llm_max_wait")


@verb
def redteam(parser: argparse.ArgumentParser) -> Handler:
    """Red-team a model: iterate HRRT levels 2, 3 and 4 with a blue team.

    Each iteration analyses the current hypothesis (HRRT2 possibilities, HRRT3
    assumptions), asks the dialogue-tree questions its findings prompt (HRRT4) and
    applies the approved edits of the blue team's answers, giving the next hypothesis.
    The run stops when an iteration adds no edit (saturation) or after --iterations.

    Blue teams (--blue):
      person        answer at this terminal (questions on stderr, answers on stdin)
      replay:FILE   replay a recorded session file (byte-identical hypotheses)
      llm           an OpenAI-compatible endpoint: HRRT_LLM_URL, HRRT_LLM_MODEL and
                    HRRT_LLM_API_KEY from the environment; --llm-timeout,
                    --llm-retries, --llm-backoff and --llm-max-wait say how long to
                    wait and how often to retry (HTTP 429 and 5xx only)
      world:FILE    a domain expert who knows the reference world FILE (world.pddl, with
                    the unsafe conditions of catalogue.yaml beside it) and answers only
                    what is asked; --blue-error-rate P and --seed S make it wrong at
                    rate P (seeded)
    Approval (--approve) of every proposed edit: interactive (default for person and
    llm), recorded (the replayed session's decisions; default for replay), all (default
    for world), or kinds:K1,K2 (approve only these edit kinds).

    Writes into OUT: M0.yaml, M0.domain.pddl, M0.problem.INIT.pddl, M1..., the index
    hypotheses.yaml, iteration-I/hrrt2.md, hrrt3.md, hrrt4.md, changelog.md and
    session.yaml (the answers of this run, replayable). session.yaml is written after
    every answer: when the blue team fails part-way (an LLM endpoint that gives up, input
    that ends), the command exits with status 2 and session.yaml keeps every answer before.

    Example: hrrt redteam --model models/hrrt/lunar_habitat/M0.yaml --iterations 5
               --blue replay:models/hrrt/lunar_habitat/session.yaml --out run
    """
    parser.add_argument("--model", required=True, type=Path, metavar="MODEL",
                        help="the initial hypothesis M0 (YAML, format hrrt-model/1)")
    parser.add_argument("--iterations", type=_positive_int, default=5, metavar="N",
                        help="most iterations (default: 5; fewer at saturation)")
    parser.add_argument("--blue", required=True, metavar="BLUE",
                        help="blue team: person, replay:FILE, llm or world:FILE")
    parser.add_argument("--out", required=True, type=Path, metavar="OUT",
                        help="output directory (created if missing)")
    parser.add_argument("--approve", default=None, metavar="POLICY",
                        help="interactive, recorded, all or kinds:K1,K2 (default: recorded "
                             "for replay, else interactive)")
    parser.add_argument("--record", type=Path, default=None, metavar="FILE",
                        help="also write the session (answers, edits, approvals) to FILE")
    parser.add_argument("--member", default="person", metavar="NAME",
                        help="name of the person answering (--blue person; default: person)")
    parser.add_argument("--dialogue", type=Path, action="append", default=[], metavar="FILE",
                        help="an extra dialogue tree (repeatable); the general tree and the "
                             "model domain's tree are always used")
    parser.add_argument("--bound", type=_positive_int, default=None, metavar="N",
                        help="most states HRRT2 explores per iteration (default: 100000)")
    parser.add_argument("--force", action="store_true",
                        help="replace the outputs of an earlier run in OUT")
    parser.add_argument("--level-snapshots", action="store_true",
                        help="also keep the hypothesis after HRRT2, HRRT3 and HRRT4 of every "
                             "iteration (OUT/levels/M<i>-L<level>.yaml; questions taken level "
                             "by level)")
    world = parser.add_argument_group("world blue team (--blue world:FILE only)")
    world.add_argument("--blue-error-rate", type=float, default=None, metavar="P",
                       help="probability that the expert's answer to a yes/no probe is "
                            "wrong (default: 0)")
    world.add_argument("--seed", type=_non_negative_int, default=None, metavar="S",
                       help="seed of the expert's errors (default: 0)")
    llm = parser.add_argument_group("LLM blue team (--blue llm only)")
    llm.add_argument("--llm-timeout", type=_seconds(True), default=None, metavar="S",
                     help="the most seconds one request may take; a request that times out "
                          "is an error, not retried (default: 120)")
    llm.add_argument("--llm-retries", type=_non_negative_int, default=None, metavar="N",
                     help="retries of a request answered with HTTP 429 or 5xx; any other "
                          "failure is not retried (default: 3; 0: none)")
    llm.add_argument("--llm-backoff", type=_seconds(False), default=None, metavar="S",
                     help="seconds before the first retry, doubled before each next one; "
                          "a longer Retry-After (in seconds) from the server is waited "
                          "instead (default: 1)")
    llm.add_argument("--llm-max-wait", type=_seconds(False), default=None, metavar="S",
                     help="the longest wait before a retry, Retry-After included "
                          "(default: 60)")

    def run(args: argparse.Namespace) -> int:
        from hrrt.blueteam import (
            ApproveAll,
            ApproveKinds,
            BlueTeamError,
            InteractiveApproval,
            PersonBlueTeam,
            RecordedApproval,
            ReplayBlueTeam,
            Session,
        )
        from hrrt.dialogue import trees_for
        from hrrt.levels import DEFAULT_BOUND
        from hrrt.model import load_model
        from hrrt.redteam import INDEX, clean_run_dir, red_team, write_run

        out: Path = args.out
        if out.exists() and not out.is_dir():
            raise CliError(f"--out {out}: exists and is not a directory")
        if (out / INDEX).exists() and not args.force:
            raise CliError(f"--out {out}: holds an earlier run ({INDEX}); pass --force to "
                           "replace it")
        model = load_model(args.model)
        trees = trees_for(model, args.dialogue)
        blue_arg: str = args.blue
        replay = None
        llm_given = [name for name in _LLM_OPTIONS if getattr(args, name) is not None]
        if llm_given and blue_arg != "llm":
            raise CliError(f"--{llm_given[0].replace('_', '-')} applies to --blue llm only")
        world_given = [n for n in ("blue_error_rate", "seed") if getattr(args, n) is not None]
        if world_given and not blue_arg.startswith("world:"):
            raise CliError(f"--{world_given[0].replace('_', '-')} applies to --blue world:FILE "
                           "only")
        if blue_arg == "person":
            blue = PersonBlueTeam(sys.stdin, sys.stderr, member=args.member)
            default, who = "interactive", f"person {args.member}"
        elif blue_arg.startswith("replay:") and blue_arg[len("replay:"):]:
            replay = ReplayBlueTeam.from_file(blue_arg[len("replay:"):])
            blue, default, who = replay, "recorded", "replay"
            if replay.session.model and replay.session.model != model.name:
                _progress(f"warning: the session was recorded for model "
                          f"{replay.session.model!r}, not {model.name!r}")
        elif blue_arg == "llm":
            from hrrt.llm import LlmBlueTeam

            options = {name[len("llm_"):]: getattr(args, name) for name in llm_given}
            blue = LlmBlueTeam.from_env(progress=_progress, **options)
            default, who = "interactive", f"language model {blue.model}"
        elif blue_arg.startswith("world:") and blue_arg[len("world:"):]:
            from hrrt.world_blue import WorldBlueTeam

            rate = args.blue_error_rate or 0.0
            if not 0.0 <= rate <= 1.0:
                raise CliError(f"--blue-error-rate {rate}: expected a probability in [0, 1]")
            blue = WorldBlueTeam.from_file(blue_arg[len("world:"):], rate, args.seed or 0)
            default = "all"
            who = (f"world model {blue_arg[len('world:'):]}, error rate {rate}, "
                   f"seed {args.seed or 0}")
        else:
            raise CliError(f"--blue {blue_arg!r}: expected person, replay:FILE, llm or "
                           "world:FILE")
        policy = args.approve or default
        if policy == "interactive":
            approver = InteractiveApproval(sys.stdin, sys.stderr,
                                           args.member if blue_arg == "person" else "person")
        elif policy == "recorded":
            if replay is None:
                raise CliError("--approve recorded needs --blue replay:FILE")
            approver = RecordedApproval()
        elif policy == "all":
            approver = ApproveAll()
        elif policy.startswith("kinds:"):
            approver = ApproveKinds([k for k in policy[len("kinds:"):].split(",") if k])
        else:
            raise CliError(f"--approve {policy!r}: expected interactive, recorded, all or "
                           "kinds:K1,K2")
        if args.force:
            clean_run_dir(out)
        header = (f"Blue-team session recorded by hrrt redteam for model {model.name}\n"
                  f"(blue team: {who}; approval: {policy}). Replay it with\n"
                  f"--blue replay:FILE.")
        session = Session(model.name, header=header, autosave=out / "session.yaml")
        try:
            result = red_team(model, blue, approver, iterations=args.iterations, trees=trees,
                              bound=args.bound or DEFAULT_BOUND, progress=_progress,
                              session=session, level_snapshots=args.level_snapshots)
        except BlueTeamError as exc:
            if not session.entries:
                raise
            kept = [session.save(path) for path in (out / "session.yaml", args.record)
                    if path is not None]
            raise CliError(f"{exc}; the {len(session.entries)} answer(s) before it are in "
                           f"{' and '.join(str(p) for p in kept)}") from exc
        result.source = args.model.name
        paths = write_run(result, out)
        if args.record is not None:
            result.session.save(args.record)
            _progress(f"recorded the session in {args.record}")
        if replay is not None:
            if replay.unanswered:
                _progress(f"replay: {len(replay.unanswered)} question(s) had no recorded answer")
            unused = replay.unused()
            if unused:
                _progress(f"replay: {len(unused)} recorded answer(s) were not asked: "
                          f"{', '.join(unused)}")
        hyps = result.hypotheses
        _progress(f"wrote {len(paths)} files into {out}")
        print(f"{model.name}: {len(hyps)} hypotheses ({', '.join(hyps.names)}) after "
              f"{hyps.iterations_run} iteration(s), stopped at {hyps.stop_reason}; "
              f"{sum(it.n_applied for it in result.iterations)} edit(s) applied; "
              f"outputs in {out}")
        return 0

    return run


@verb
def export_pddl(parser: argparse.ArgumentParser) -> Handler:
    """Export a model to STRIPS PDDL (domain and one problem per initial state).

    Writes STEM.domain.pddl and STEM.problem.INIT.pddl into OUT (STEM: the model file's
    name without .yaml).  With --check, parse and ground the export with pyperplan,
    compare it with the model and search a plan for each problem.

    Example: hrrt export-pddl --model models/hrrt/lunar_habitat/M0.yaml --out /tmp/pddl --check
    """
    parser.add_argument("--model", required=True, type=Path, metavar="MODEL",
                        help="model file (YAML, format hrrt-model/1)")
    parser.add_argument("--out", required=True, type=Path, metavar="OUT",
                        help="output directory (created if missing)")
    parser.add_argument("--check", action="store_true",
                        help="round-trip the export through pyperplan and plan")

    def run(args: argparse.Namespace) -> int:
        from hrrt.model import load_model
        from hrrt.pddl import check_round_trip, plan, write_pddl

        if args.out.exists() and not args.out.is_dir():
            raise CliError(f"--out {args.out}: exists and is not a directory")
        model = load_model(args.model)
        stem = args.model.name[:-5] if args.model.name.endswith(".yaml") else args.model.stem
        paths = write_pddl(model, args.out, stem)
        print("wrote " + ", ".join(str(p) for p in paths))
        if args.check:
            check_round_trip(model)
            print(f"{model.name}: pyperplan parses and grounds the export; it matches the model")
            for init in model.initial:
                steps = plan(model, init)
                print(f"plan from {init.name}: "
                      + ("none (unsolvable)" if steps is None
                         else f"{len(steps)} steps: {' '.join(steps) or '(empty)'}"))
        return 0

    return run


def _planner_args(parser: argparse.ArgumentParser, seed: int, n: int) -> None:
    parser.add_argument("--models", type=Path, default=Path("models/hrrt"), metavar="DIR",
                        help="folder of the domains (DIR/<domain>/catalogue.yaml and run/; "
                             "default: models/hrrt)")
    parser.add_argument("--seed", type=_non_negative_int, default=seed,
                        help=f"seed of the task generator (default: {seed})")
    parser.add_argument("--n", type=_positive_int, default=n, metavar="N",
                        help=f"tasks per domain (default: {n})")
    parser.add_argument("--timeout", type=float, default=10.0, metavar="S",
                        help="time limit per task in seconds (default: 10)")
    parser.add_argument("--jobs", type=_positive_int, default=2, metavar="J",
                        help="worker processes (default: 2)")


def _command(verb_name: str) -> str:
    return " ".join([PROG, verb_name] + [a for a in sys.argv[2:]]) if len(sys.argv) > 1 \
        and sys.argv[1] == verb_name else f"{PROG} {verb_name}"


@verb
def plan_table(parser: argparse.ArgumentParser) -> Handler:
    """Table I: validated planning success of every hypothesis of the eight domains.

    For each domain (MODELS/<domain>/catalogue.yaml and its red-teaming run MODELS/<domain>/run)
    draw N seeded tasks and plan each on every hypothesis M0..MN; a task counts as solved
    only when hrrt.strips.validate replays the plan to the goal without entering an unsafe
    state.  Reports validated success, no plan, invalid plan, parse/grounding error and
    timeout per hypothesis and for the hybrid set {M0..MN}.  Writes table1.md, table1.csv,
    results.csv, success_by_iteration.png and tasks/<domain>.yaml into OUT.

    Example: hrrt plan-table --out models/plan_eval/table1
    """
    from hrrt.planeval import PLANNERS
    from hrrt.planreport import DOMAINS

    parser.add_argument("--out", required=True, type=Path, metavar="OUT")
    parser.add_argument("--planner", default="gbf", choices=list(PLANNERS),
                        help="gbf (pyperplan greedy best-first + hFF, default), astar "
                             "(pyperplan A* + hFF), fd-gbf or fd-astar (Fast Downward)")
    parser.add_argument("--domains", default="all", metavar="D1,D2",
                        help=f"comma-separated domains (default: all: {', '.join(DOMAINS)})")
    parser.add_argument("--world", default=None, metavar="auto|PATH",
                        help="also replay every plan in a reference world: auto "
                             "(MODELS/<domain>/world.pddl) or a path with {domain}")
    _planner_args(parser, 0, 50)

    def run(args: argparse.Namespace) -> int:
        from hrrt.planreport import table1

        domains = DOMAINS if args.domains == "all" else tuple(args.domains.split(","))
        try:
            r = table1(args.models, args.out, seed=args.seed, n=args.n, planner=args.planner,
                       timeout=args.timeout, jobs=args.jobs, domains=domains,
                       command=_command("plan-table"), world=args.world)
        except ValueError as exc:
            if str(exc).startswith("--world"):
                raise CliError(str(exc)) from exc
            raise
        o = r["overall"]
        world = ""
        if args.world:
            world = (f"; valid in the world: M0 {o['M0']['world_rate']:.3f}, last hypotheses "
                     f"{o['final']['world_rate']:.3f} (world replay {r['world_wall']:.1f} s)")
        print(f"{len(r['results'])} runs in {r['wall']:.1f} s; validated success: M0 "
              f"{o['M0']['rate']:.3f}, last hypotheses {o['final']['rate']:.3f}, hybrid "
              f"{o['hybrid']['rate']:.3f}{world}; outputs in {args.out}")
        return 0

    return run


@verb
def plan_world(parser: argparse.ArgumentParser) -> Handler:
    """Check that every task is solvable in its domain's reference world.

    Draws N seeded tasks per domain, writes each one's world problem (hrrt.world) and plans
    it with Fast Downward, never through an unsafe state; the plan found is then stepped in
    the world.  Writes solvable.md (the tasks that are not solvable listed apart) and
    solvable.csv into OUT.

    Example: hrrt plan-world --out models/plan_eval/world
    """
    from hrrt.planreport import DOMAINS

    parser.add_argument("--out", required=True, type=Path, metavar="OUT")
    parser.add_argument("--domains", default="all", metavar="D1,D2")
    parser.add_argument("--world", default="auto", metavar="auto|PATH")
    _planner_args(parser, 0, 50)

    def run(args: argparse.Namespace) -> int:
        from hrrt.planeval import fast_downward_path
        from hrrt.planreport import world_solvability

        if fast_downward_path() is None:
            raise CliError("Fast Downward is not installed: pip install up-fast-downward==1.0.0")
        domains = DOMAINS if args.domains == "all" else tuple(args.domains.split(","))
        try:
            r = world_solvability(args.models, args.out, seed=args.seed, n=args.n,
                                  timeout=args.timeout, jobs=args.jobs, domains=domains,
                                  world=args.world, command=_command("plan-world"))
        except ValueError as exc:
            raise CliError(str(exc)) from exc
        print(f"{len(r['rows']) - len(r['unsolvable'])}/{len(r['rows'])} tasks solvable in the "
              f"world ({r['wall']:.1f} s); outputs in {args.out}")
        return 0

    return run


@verb
def plan_ablation(parser: argparse.ArgumentParser) -> Handler:
    """Ablation and saturation: the hypothesis after each HRRT level of each iteration.

    Reads MODELS/<domain>/run/levels (written by hrrt redteam --level-snapshots), draws N
    seeded tasks and plans each on M0 and every snapshot.  Writes ablation.md, ablation.csv,
    results.csv and ablation.png into OUT.

    Example: hrrt plan-ablation --out models/plan_eval/ablation
    """
    from hrrt.planeval import PLANNERS

    parser.add_argument("--out", required=True, type=Path, metavar="OUT")
    parser.add_argument("--domain", default="mars_science")
    parser.add_argument("--planner", default="gbf", choices=list(PLANNERS))
    _planner_args(parser, 1, 200)

    def run(args: argparse.Namespace) -> int:
        from hrrt.planreport import ablation

        r = ablation(args.models, args.out, domain=args.domain, seed=args.seed, n=args.n,
                     planner=args.planner, timeout=args.timeout, jobs=args.jobs,
                     command=_command("plan-ablation"))
        last = r["rows"][-1]
        print(f"{len(r['rows'])} models in {r['wall']:.1f} s; M0 {r['rows'][0]['rate']:.3f}, "
              f"last {last['model']} {last['rate']:.3f}; outputs in {args.out}")
        return 0

    return run


@verb
def plan_compare(parser: argparse.ArgumentParser) -> Handler:
    """Compare planners (pyperplan, Fast Downward) on the same tasks: time and plan length.

    Runs the last hypothesis of every domain on the same N seeded tasks per domain with each
    planner.  Fast Downward comes from the optional up-fast-downward package.  Writes
    compare.md, compare.csv, results.csv and compare.png into OUT.

    Example: hrrt plan-compare --out models/plan_eval/planners --planners gbf,fd-gbf
    """
    parser.add_argument("--out", required=True, type=Path, metavar="OUT")
    parser.add_argument("--planners", default="gbf,fd-gbf", metavar="P1,P2")
    _planner_args(parser, 0, 50)

    def run(args: argparse.Namespace) -> int:
        from hrrt.planeval import PLANNERS, fast_downward_path
        from hrrt.planreport import compare_planners

        planners = [p for p in args.planners.split(",") if p]
        unknown = [p for p in planners if p not in PLANNERS]
        if unknown:
            raise CliError(f"--planners: unknown {', '.join(unknown)} (known: {', '.join(PLANNERS)})")
        if any(p.startswith("fd") for p in planners) and fast_downward_path() is None:
            raise CliError("Fast Downward is not installed: pip install up-fast-downward==1.0.0")
        r = compare_planners(args.models, args.out, planners=planners, seed=args.seed,
                             n=args.n, timeout=args.timeout, jobs=args.jobs,
                             command=_command("plan-compare"))
        for row in r["rows"]:
            print(f"{row['planner']}: {row['success']} validated, mean {row['mean_time_s']:.4f} s "
                  f"per task, mean plan length {row['mean_plan_length']:.2f}")
        return 0

    return run


@verb
def plan_eval(parser: argparse.ArgumentParser) -> Handler:
    """Score PDDL problems on a hypothesis set or on domain files (validated plans only).

    --hypothesis FILE (repeatable): every hypothesis is scored on every task, so H files and
    T problems give H x T (hypothesis, task) pairs; the files may share one domain name
    (model0.pddl ... model5.pddl of one domain).  --domain FILE (repeatable) instead pairs each
    problem with the domain files its (:domain NAME) names.

    Typed STRIPS is planned with --planner (pyperplan by default).  Anything beyond it
    (or, not, when, forall, exists, =, constants, type hierarchies) is read by unified-planning
    and planned by Fast Downward (up-fast-downward); the plan is then stepped through
    unified-planning's simulator.  A plan counts only when the validator replays it to the goal
    without entering an unsafe state: a '; hrrt-unsafe NAME: literals' comment line of the
    problem, or an atom whose predicate starts with --unsafe-prefix.

    Every pair gets exactly one status: success, no_plan, invalid_plan, unsupported (a
    feature no planner here plans, e.g. numeric fluents or durative actions; the features are
    named), parse_error (the file and the reader's line) or timeout.  No file stops the run; a
    file that does not exist is a usage error.  The last line gives the totals, which add up
    to the number of pairs.  Writes summary.md, results.csv and summary.png into OUT.

    Example: hrrt plan-eval --hypothesis 'hyps/model*.pddl' --tasks problems/ --out /tmp/scores
    """
    from hrrt.planeval import PLANNERS

    files = parser.add_mutually_exclusive_group(required=True)
    files.add_argument("--hypothesis", type=Path, action="append", metavar="H.pddl",
                       help="a hypothesis (a domain file) or a quoted glob of them, scored on "
                            "every task (repeatable)")
    files.add_argument("--domain", type=Path, action="append", metavar="D.pddl",
                       help="a domain file, scored on the problems whose (:domain NAME) names "
                            "it (repeatable)")
    parser.add_argument("--tasks", required=True, action="append", metavar="DIR_OR_GLOB",
                        help="problem files: a folder (all *.pddl under it) or a glob, quoted "
                             "(repeatable)")
    parser.add_argument("--out", required=True, type=Path, metavar="OUT",
                        help="output folder (created if missing)")
    parser.add_argument("--planner", default="gbf", choices=list(PLANNERS),
                        help="planner of typed STRIPS: gbf (pyperplan greedy best-first + hFF, "
                             "default), astar (pyperplan A* + hFF), fd-gbf or fd-astar (Fast "
                             "Downward); beyond STRIPS, Fast Downward with the matching search")
    parser.add_argument("--timeout", type=float, default=10.0, metavar="S",
                        help="time limit per pair in seconds (default: 10)")
    parser.add_argument("--jobs", type=_positive_int, default=2, metavar="J",
                        help="worker processes (default: 2)")
    parser.add_argument("--unsafe-prefix", default="unsafe", metavar="PREFIX",
                        help="a state holding an atom whose predicate starts with PREFIX is "
                             "unsafe (default: unsafe; '' turns it off)")
    parser.add_argument("--world", type=Path, default=None, metavar="WORLD.pddl",
                        help="a reference world (hrrt.world): replay every plan in it too "
                             "(the problems must be task PDDL written by hrrt plan-tasks)")

    def run(args: argparse.Namespace) -> int:
        from hrrt.planreport import plan_eval as score

        if args.world is not None and not args.world.is_file():
            raise CliError(f"--world {args.world}: no such file")
        r = score(args.domain or (), args.tasks, args.out, hypotheses=args.hypothesis or (),
                  planner=args.planner, timeout=args.timeout, jobs=args.jobs,
                  unsafe_prefix=args.unsafe_prefix or None, command=_command("plan-eval"),
                  world=args.world)
        for note in r["notes"]:
            _progress(note)
        print(f"outputs in {args.out}")
        if "world" in r:
            print(f"valid in the world: {r['world']['world_success']}/{r['pairs']} pairs")
        print(r["total"])
        return 0

    return run


@verb
def plan_tasks(parser: argparse.ArgumentParser) -> Handler:
    """Write the seeded tasks of a domain's failure-case catalogue (YAML) and their PDDL.

    With --model, also write the task PDDL for that hypothesis (DOMAIN.pddl and one
    problem per task, with its '; hrrt-unsafe' lines), ready for hrrt plan-eval.

    Example: hrrt plan-tasks --catalogue models/hrrt/travel/catalogue.yaml --out /tmp/t
    """
    parser.add_argument("--catalogue", required=True, type=Path, metavar="FILE")
    parser.add_argument("--out", required=True, type=Path, metavar="OUT")
    parser.add_argument("--model", type=Path, default=None, metavar="MODEL")
    parser.add_argument("--seed", type=_non_negative_int, default=0)
    parser.add_argument("--n", type=_positive_int, default=50)

    def run(args: argparse.Namespace) -> int:
        from hrrt.tasks import generate, load_catalogue, tasks_to_yaml

        cat = load_catalogue(args.catalogue)
        tasks = generate(cat, args.n, args.seed)
        args.out.mkdir(parents=True, exist_ok=True)
        (args.out / f"{cat.domain}.tasks.yaml").write_text(tasks_to_yaml(cat, tasks),
                                                            encoding="utf-8")
        if args.model is not None:
            from hrrt.model import load_model
            from hrrt.planeval import compile_task

            model = load_model(args.model)
            for t in tasks:
                ct = compile_task(model, cat, t)
                (args.out / f"{t.id}.pddl").write_text(ct.problem, encoding="utf-8")
            (args.out / f"{cat.domain}.domain.pddl").write_text(ct.domain, encoding="utf-8")
        print(f"{cat.domain}: {len(tasks)} tasks (seed {args.seed}) in {args.out}")
        return 0

    return run


def _int_at_least(minimum: int, what: str):
    """An argparse type: an integer >= `minimum`, else a usage error naming `what`."""
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            value = minimum - 1
        if value < minimum:
            raise argparse.ArgumentTypeError(f"expected a {what} integer, got {text!r}")
        return value
    return parse


_positive_int = _int_at_least(1, "positive")
_non_negative_int = _int_at_least(0, "non-negative")


@verb
def knowledge_extend(parser: argparse.ArgumentParser) -> Handler:
    """Add what red-teaming found to an environment's hazard knowledge, once a person approves.

    FILE is a red-teamed hypothesis (an hrrt model YAML, e.g. the last M^i of a red-teaming
    run) or the proposals.json of `hrrt falsify --propose`. Each candidate change is shown
    with its provenance: a hazard the knowledge lacks, or a known hazard whose likelihood,
    consequence, consequence states or mitigation the hypothesis changed. Only the approved
    changes are written, and each changed hazard's source names who approved it. A falsified
    finding routed to the detector or the executor is listed and never added: the RMAUM
    cannot fix a blind spot. Retrain the RMAUM on the written knowledge next.

    Approval (--approve): interactive (ask y/n for each change; the default when stdin is a
    terminal), all, names:N1,N2 (approve these hazards only) or none (list, write nothing).

    Example: hrrt knowledge-extend --env lunar_habitat \\
        --from models/hrrt/lunar_habitat/run/M2.yaml --approve all --approver "A. Reviewer" \\
        --out lunar_habitat.yaml
    """
    parser.add_argument("--env", required=True, help="environment name or knowledge YAML")
    parser.add_argument("--from", dest="hypothesis", required=True, type=Path, metavar="FILE",
                        help="red-teamed hypothesis (hrrt model YAML) or falsify proposals.json")
    parser.add_argument("--out", required=True, type=Path, help="extended knowledge YAML")
    parser.add_argument("--approve", default=None, metavar="POLICY",
                        help="interactive, all, names:N1,N2 or none (default: interactive on a "
                             "terminal, else required)")
    parser.add_argument("--approver", default=None, metavar="NAME",
                        help="who approves, recorded in each changed hazard's source (default: "
                             "person when interactive, policy:approve-all / policy:approve-names "
                             "else)")

    def run(args: argparse.Namespace) -> int:
        import json

        import yaml

        from hrrt import extend
        from hrrt.knowledge import load_environment
        from hrrt.model import load_model

        knowledge = load_environment(args.env)
        refused: list = []
        if args.hypothesis.suffix == ".json":
            try:
                proposals = json.loads(args.hypothesis.read_text(encoding="utf-8"))
            except OSError as e:
                raise CliError(f"{args.hypothesis}: cannot read the file: {e.strerror or e}")
            except json.JSONDecodeError as e:
                raise CliError(f"{args.hypothesis}: malformed JSON at line {e.lineno}: {e.msg}")
            changes, refused = extend.changes_from_proposals(knowledge, proposals,
                                                             args.hypothesis)
        else:
            changes = extend.changes_from_hypothesis(knowledge, load_model(args.hypothesis),
                                                     args.hypothesis)
        policy = args.approve or ("interactive" if sys.stdin.isatty() else None)
        if policy is None:
            raise CliError("stdin is not a terminal: say how the changes are approved with "
                           "--approve all, names:N1,N2 or none")
        names = {c.name for c in changes}
        if policy.startswith("names:"):
            wanted = [n for n in policy[len("names:"):].split(",") if n]
            unknown = sorted(set(wanted) - names)
            if unknown or not wanted:
                raise CliError(f"--approve {policy}: no proposed change for "
                               f"{', '.join(unknown) or '(no name given)'} (proposed: "
                               f"{', '.join(sorted(names)) or 'none'})")
        elif policy not in ("interactive", "all", "none"):
            raise CliError(f"--approve {policy!r}: expected interactive, all, names:N1,N2 or "
                           "none")
        for r in refused:
            print(f"not for the knowledge: {r.name}, {r.describe()}")
        approved = []
        for change in changes:
            print(f"proposed: {change.summary()}")
            print(f"  source: {change.hazard.source}")
            if policy == "all":
                ok = True
            elif policy == "none":
                ok = False
            elif policy == "interactive":
                ok = _ask_yes_no("Apply this change to the knowledge? [y/n] ")
            else:
                ok = change.name in policy[len("names:"):].split(",")
            if ok:
                approved.append(change)
        approver = args.approver or {"interactive": "person", "all": "policy:approve-all"}.get(
            policy, "policy:approve-names")
        if not approved:
            print(f"{len(changes)} change(s) proposed, none approved; {args.out} not written")
            return 0
        extended = extend.apply_changes(knowledge, approved, approver)
        args.out.write_text(yaml.safe_dump(extended.to_dict(), sort_keys=False, width=96))
        for change in approved:
            print(f"approved by {approver}: {change.summary()}")
        print(f"{len(approved)} of {len(changes)} change(s) approved; wrote {args.out}")
        return 0

    return run


def _ask_yes_no(prompt: str) -> bool:
    """Ask on stderr until stdin answers y or n; a closed stdin is a usage error."""
    while True:
        print(prompt, end="", file=sys.stderr, flush=True)
        line = sys.stdin.readline()
        if not line:
            raise CliError("interactive approval: input ended before a decision")
        reply = line.strip().lower()
        if reply in ("y", "yes"):
            return True
        if reply in ("n", "no"):
            return False
        print("Please answer y or n.", file=sys.stderr)


_NEEDS_DETECTOR = ("this verb needs the hazard_detector_tools and hazard_detector packages "
                   "(src/hazard_detector_tools, src/hazard_detector): run `make setup`, then "
                   "`source scripts/env.sh`")
_DETECTOR_PACKAGES = ("hazard_detector_tools", "hazard_detector")


def _detector_arguments(parser: argparse.ArgumentParser, add: str) -> None:
    """Add the detector tooling's own options for a verb (its argparse-only ``commands`` module).

    Without the package the verb still gets a parser, and says what is missing when run.
    """
    try:
        from hazard_detector_tools import commands
    except ImportError:
        _accept_any_arguments(parser)
        return
    getattr(commands, add)(parser)


def _accept_any_arguments(parser: argparse.ArgumentParser) -> None:
    """Let a verb whose options are unknown reach its handler, which explains what is missing.

    (A REMAINDER positional would not do: argparse rejects a leading ``--option`` first.)
    """
    parse = parser.parse_known_args

    def parse_known_args(args=None, namespace=None):
        if args and any(a in ("-h", "--help") for a in args):
            return parse(args, namespace)  # the verb's description
        namespace = namespace if namespace is not None else argparse.Namespace()
        namespace.handler = parser.get_default("handler")
        namespace.rest = list(args or [])
        return namespace, []

    parser.parse_known_args = parse_known_args  # type: ignore[method-assign]


def _detector_module(name: str):
    """Import ``hazard_detector_tools.<name>`` when a verb runs, naming what is missing."""
    import importlib

    try:
        return importlib.import_module(f"hazard_detector_tools.{name}")
    except ModuleNotFoundError as exc:
        if (exc.name or "").split(".")[0] not in _DETECTOR_PACKAGES:
            raise  # the package is there, one of its dependencies is not
        raise ModuleNotFoundError(f"{_NEEDS_DETECTOR} ({exc})", name=exc.name) from exc


@verb
def detect_eval(parser: argparse.ArgumentParser) -> Handler:
    """Measure hazard detection on fresh renders, per hazard and lighting band.

    Renders N seeded frames of the environment's scene (lighting stratified over the bands
    of --lighting, half the frames tinted, camera noise) with the person placed in the
    workspace, outside it, on its edge or absent, and scores five single-frame detectors
    against the simulator's ground truth: colour blobs without lighting normalisation (the
    paper's plain HSV threshold), colour blobs after normalisation (the node), YOLO alone,
    the node's fusion of both, and the un-normalised blobs fused with YOLO. Reports
    precision, recall and frame latency per detector, per lighting band, tinted against
    untinted and per placement, and the node's whole per-frame rate. Writes
    detect_eval.json, detect_eval.md and recall_vs_lighting.png into OUT.

    Needs the ROS workspace's hazard_detector_tools, hazard_detector and safety_sim packages
    (MuJoCo, OpenCV).

    Example: hrrt detect-eval --env household --n 300 --seed 1 --lighting 0.2:2.0 --out /tmp/ev
    """
    _detector_arguments(parser, "add_detect_eval_arguments")

    def run(args: argparse.Namespace) -> int:
        evaluation = _detector_module("detect_eval")
        _progress(f"detect-eval: {args.env}, {args.n} frames, seed {args.seed}")
        return evaluation.run(args, command=_command("detect-eval"))

    return run


@verb
def train_detector(parser: argparse.ArgumentParser) -> Handler:
    """Train the YOLO hazard detector from scratch on labelled renders (CPU, offline).

    Renders a labelled dataset of the MuJoCo scenes (unless --data names one), trains a
    YOLO11n from its yaml with ultralytics (per-epoch progress bars), evaluates mAP50 and
    mAP50-95 on the test split per class and lighting band (and on --heldout fresh renders),
    writes the run's metrics.json into --out and, with --export, the ONNX model, its
    class-list sidecar and its model card. --card only rewrites a model card.

    Needs the training dependencies (requirements-train.txt: torch, ultralytics, onnx),
    which `make setup-train` installs; no node imports them.

    Example: hrrt train-detector --generate 600 --seed 0 --epochs 30 --out .yolo/runs/v2
               --export models/detector/hazard_yolo.onnx
    """
    _detector_arguments(parser, "add_train_arguments")

    def run(args: argparse.Namespace) -> int:
        from importlib.util import find_spec

        training = _detector_module("train_detector")
        missing = [m for m in ("torch", "ultralytics") if find_spec(m) is None]
        if missing and not args.card:
            raise ModuleNotFoundError(
                f"training needs {' and '.join(missing)}: .venv/bin/pip install --no-deps -r "
                "requirements-train.txt (make setup-train does)",
                name=missing[0])
        if not args.card:
            _progress("train-detector: rendering, then training (ultralytics prints each epoch)")
        return training.run(args, command=_command("train-detector"))

    return run


RENDERING_VERBS = ("detect-eval", "train-detector", "trials", "falsify")  # they render MuJoCo scenes


def _check_rendering() -> None:
    """Fail at once, naming the fix, where MuJoCo cannot render (never with a failed trial).

    The check renders in a child process: MuJoCo's EGL context must not enter the verb's own
    process (ultralytics' first prediction after an EGL render there crashes). Importing
    safety_sim chooses MuJoCo's EGL back-end when MUJOCO_GL is unset and no display is present;
    the verbs' own imports and child processes make the same choice.
    """
    import subprocess

    from importlib.util import find_spec

    if find_spec("safety_sim") is None:
        raise ModuleNotFoundError(f"{_NEEDS_DETECTOR} (No module named 'safety_sim')",
                                  name="safety_sim")
    code = ("import sys\n"
            "from safety_sim.gl import RenderingUnavailable, check_rendering\n"
            "try:\n"
            "    check_rendering('this verb')\n"
            "except RenderingUnavailable as e:\n"
            "    print(e)\n"
            "    sys.exit(3)\n")
    run = subprocess.run([sys.executable, "-W", "ignore", "-c", code], capture_output=True,
                         text=True, timeout=120)
    if run.returncode == 3:
        raise OSError(run.stdout.strip().splitlines()[-1])
    if run.returncode != 0:
        detail = " ".join((run.stderr.strip().splitlines() or ["no output"])[-1].split())
        raise OSError(f"this verb needs MuJoCo rendering, and the check crashed "
                      f"(exit {run.returncode}: {detail})")


def build_parser() -> argparse.ArgumentParser:
    """Build the ``hrrt`` argument parser with every registered verb."""
    parser = argparse.ArgumentParser(
        prog=PROG,
        description=(
            "HRRT safety tools: hazard knowledge, risk math and the risk mitigating "
            "action-utility model (RMAUM) of the lunar habitat and household environments, "
            "and the red-teaming engine (HRRT levels 2-4) with PDDL export."
        ),
        epilog=f"Run '{PROG} VERB --help' for the options of a verb.",
    )
    from hrrt import __version__

    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB", title="verbs")
    sub.required = True
    from hrrt.ros_verbs import ROS_VERBS  # bag, operator, trials: need ROS only when run

    for configure in [*_VERBS, *ROS_VERBS]:
        doc = textwrap.dedent(configure.__doc__ or "").strip()
        summary = doc.splitlines()[0] if doc else ""
        rest = doc.split("\n", 1)[1] if "\n" in doc else ""
        verb_parser = sub.add_parser(
            configure.__name__.replace("_", "-"),
            help=summary,
            description=summary + ("\n" + textwrap.dedent(rest) if rest else ""),
            formatter_class=argparse.RawDescriptionHelpFormatter,
        )
        verb_parser.set_defaults(handler=configure(verb_parser))
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``hrrt`` command line and return its exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.verb in RENDERING_VERBS:
            _check_rendering()
        return int(args.handler(args))
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    except (ValueError, OSError) as exc:
        message = " ".join(str(exc).split()) or type(exc).__name__
        print(f"{PROG} {args.verb}: error: {message}", file=sys.stderr)
        return 2
    except ModuleNotFoundError as exc:
        if str(exc).startswith("No module named"):
            print(f"{PROG} {args.verb}: error: missing Python package {exc.name!r} "
                  "(install the pinned requirements)", file=sys.stderr)
        else:  # a verb that explains what is missing (e.g. the ROS workspace)
            print(f"{PROG} {args.verb}: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
