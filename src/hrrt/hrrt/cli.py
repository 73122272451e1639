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


def _non_negative_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a non-negative integer, got {text!r}")
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected a non-negative integer, got {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    """Build the ``hrrt`` argument parser with every registered verb."""
    parser = argparse.ArgumentParser(
        prog=PROG,
        description=(
            "HRRT safety tools: hazard knowledge, risk math and the risk mitigating "
            "action-utility model (RMAUM) of the lunar habitat and household environments."
        ),
        epilog=f"Run '{PROG} VERB --help' for the options of a verb.",
    )
    from hrrt import __version__

    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = parser.add_subparsers(dest="verb", metavar="VERB", title="verbs")
    sub.required = True
    for configure in _VERBS:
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
        return int(args.handler(args))
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
    except (ValueError, OSError) as exc:
        message = " ".join(str(exc).split()) or type(exc).__name__
        print(f"{PROG} {args.verb}: error: {message}", file=sys.stderr)
        return 2
    except ModuleNotFoundError as exc:
        print(f"{PROG} {args.verb}: error: missing Python package {exc.name!r} "
              "(install the pinned requirements)", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
