"""CLI of the LLM layer: ``specloco llm prompt|import|aliases``, ``specloco generate``,
``specloco refine``, ``specloco generate-reward`` and ``specloco reward check``.

Provider defaults (``--provider``, or guessed from ``--model`` when no ``--base-url`` is given):

* GPT through OpenAI: ``--model gpt-5.5`` (key in ``OPENAI_API_KEY``);
* Qwen through DashScope's OpenAI-compatible endpoint: ``--model qwen3.6-plus`` (``DASHSCOPE_API_KEY``);
* Qwen on your own vLLM server: ``--provider vllm --model Qwen/Qwen3-8B`` (``http://localhost:8000/v1``);
* Qwen on Ollama: ``--provider ollama --model qwen3:8b`` (``http://localhost:11434/v1``, no key);
* anything else OpenAI-compatible: ``--base-url URL --api-key-env VAR``.
"""

from __future__ import annotations

import argparse
import functools
import json
import sys
from pathlib import Path

from specloco._cli import (ConfigFlags, Flag, add_command, add_setting, command_group, console, output_path,
                           setting_flag)
from specloco.llm.errors import ImportFormatError


_PROVIDERS_HELP = """\
providers (--provider, or guessed from --model when --base-url is not given):
  openai      https://api.openai.com/v1                               key: OPENAI_API_KEY     (gpt-5.5, ...)
  dashscope   https://dashscope-intl.aliyuncs.com/compatible-mode/v1  key: DASHSCOPE_API_KEY  (qwen3.6-plus, ...)
  vllm        http://localhost:8000/v1                                key: VLLM_API_KEY (optional)
  ollama      http://localhost:11434/v1                               no key (qwen3:8b, ...)
  openrouter  https://openrouter.ai/api/v1                            key: OPENROUTER_API_KEY (vendor/model)
A model name starting with "qwen" defaults to dashscope, one with a "/" to openrouter, others to openai.
Answers are cached by (model, messages, sampling, schema); --offline replays the cache only.
"""

_EXAMPLES = {
    "generate": """\
  specloco generate --setting mg --model gpt-5.5 --out specs/gpt-mg.yaml
  specloco generate --setting ga --model qwen3.6-plus --samples 3 --temperature 0.7 --seed 0 --out qwen-ga.yaml
  specloco generate --setting mg --provider ollama --model qwen3:8b --out local-mg.yaml
""",
    "refine": """\
  specloco refine --specs specs/gpt-mg.filtered.yaml --filter-report specs/gpt-mg.filtered.md --model gpt-5.5 \\
      --out specs/gpt-mg.r1.yaml
  specloco refine --specs specs/gpt-mg.filtered.yaml --train-run runs/gpt-mg --eval runs/gpt-mg-eval \\
      --provider ollama --model qwen3:8b --out specs/gpt-mg.r1.yaml
""",
    "generate-reward": """\
  specloco generate-reward --setting mg --model gpt-5.5 --out rewards/t2r-mg.py
  specloco generate-reward --setting ga --provider ollama --model qwen3:8b --offline --out rewards/t2r-ga.py
  specloco reward check rewards/t2r-mg.py      # the same checks, on a file written by hand
""",
}


def _epilog(command: str) -> str:
    """``command``'s ``--help`` epilog: the providers, then its own examples."""
    return f"{_PROVIDERS_HELP}examples:\n{_EXAMPLES[command]}"


@functools.cache
def _client_flags() -> ConfigFlags:
    """The connection flags of the commands that ask a model. Their configs live beside the client, the
    prompts and the STL parser, so the flags are added when such a command is parsed, not when the
    parser is built."""
    from specloco.llm.client import PROVIDERS, STRUCTURED_MODES, ClientConfig

    return ConfigFlags(ClientConfig, {
        "model": "model name as the server knows it (gpt-5.5, qwen3.6-plus, ...)",
        "provider": Flag("connection defaults (default: guessed from the model name)", choices=sorted(PROVIDERS)),
        "base_url": "OpenAI-compatible /v1 URL (overrides the provider's)",
        "api_key_env": "environment variable holding the API key",
        "timeout_s": Flag("seconds to wait for one answer", flag="--timeout"),
        "max_retries": Flag("retries on 429/5xx/timeouts", flag="--retries"),
        "structured": Flag("structured-output mode (auto: JSON schema, falling back to plain JSON)",
                           choices=STRUCTURED_MODES),
        "max_tokens": "completion token cap sent to the server",
    })


@functools.cache
def _propose_flags() -> ConfigFlags:
    from specloco.llm.propose import ProposeConfig

    return ConfigFlags(ProposeConfig, {
        "setting": setting_flag(),
        "temperature": "sampling temperature (server default if unset)",
        "seed": "sampling seed (sample i uses seed + i)",
        "max_repairs": "re-asks after an invalid answer",
        "samples": "independent answers to merge",
        "strict": "fail if any spec is still invalid after the repairs",
        "name": "spec-set name (default: the --out file's name)",
    })


@functools.cache
def _refine_flags() -> ConfigFlags:
    from specloco.llm.refine import RefineConfig

    return ConfigFlags(RefineConfig, {
        "temperature": "sampling temperature (server default if unset)",
        "seed": "sampling seed",
        "max_repairs": "re-asks after an invalid answer",
        "strict": "fail if any revised spec is still invalid after the repairs",
        "name": "name of the new spec set (default: the --out file's name)",
    })


@functools.cache
def _trial_flags() -> ConfigFlags:
    """``reward check``'s flags (:class:`~specloco.rewards.code_trial.TrialLimits` is in the rewards
    package, which loads JAX)."""
    from specloco.rewards.code import TrialLimits

    return ConfigFlags(TrialLimits, {
        "memory_mib": "trial memory limit",
        "wall_s": Flag("trial wall-clock limit in s", flag="--timeout"),
        "cpu_s": "trial CPU-time limit in s",
    })


_CACHE_HELP = "response cache folder (default ~/.cache/specloco/llm)"
_OFFLINE_HELP = "use only cached answers; fail on a cache miss"


def register(subparsers) -> None:
    sub = command_group(subparsers, "llm", "LLM prompts, recorded-output import, alias table", "llm_command")

    pr = sub.add_parser("prompt", help="print the prompt built from the grammar and the signal registry")
    add_setting(pr, required=True)
    pr.add_argument("--kind", choices=("specs", "reward"), default="specs", help="spec proposal or Text2Reward")
    pr.add_argument("--json", action="store_true", help="print messages and schema as JSON")
    pr.set_defaults(func=_prompt)

    im = sub.add_parser("import", help="import a recorded LLM output (the paper's JSON format) as a spec set")
    im.add_argument("file", help="answer file: JSON (also in a Markdown fence or prose), YAML, or a list of "
                                 "formulas; formulas plain, Unicode or LaTeX (docs/llm-notations.md)")
    add_setting(im, required=True)
    im.add_argument("--out", required=True, help="spec-set YAML to write (report written beside it)")
    im.add_argument("--name", default=None, help="spec-set name (default: from the file name)")
    im.add_argument("--model", default=None, help="model that wrote the file (recorded as provenance)")
    im.add_argument("--origin", default=None, help="where the file comes from (recorded as provenance)")
    im.set_defaults(func=_import)

    al = sub.add_parser("aliases", help="print the alias table (LLM names -> registry signals) as Markdown")
    al.set_defaults(func=_aliases)

    add_command(subparsers, "generate", _generate, "ask an LLM for a spec set (validated, repaired, cached)",
                epilog=_epilog("generate"), arguments=_generate_arguments)
    add_command(subparsers, "refine", _refine, "ask an LLM to revise a spec set's structure from its measured evidence",
                epilog=_epilog("refine"), arguments=_refine_arguments)
    add_command(subparsers, "generate-reward", _generate_reward,
                "Text2Reward: ask an LLM for reward code, check it, repair", epilog=_epilog("generate-reward"),
                arguments=_generate_reward_arguments)

    add_command(command_group(subparsers, "reward", "reward utilities", "reward_command"), "check", _reward_check,
                "run the Text2Reward code checks (AST allow-list, sandboxed trial)", arguments=_check_arguments)


def _asking(p: argparse.ArgumentParser) -> None:
    """The flags of a command that asks a model: the setting, the connection, sampling and repairs, the cache."""
    propose, client = _propose_flags(), _client_flags()
    propose.add_to(p, "setting")
    client.add_to(p, "model", "provider", "base_url", "api_key_env")
    propose.add_to(p, "temperature", "seed", "max_repairs")
    p.add_argument("--cache-dir", default=None, help=_CACHE_HELP)
    p.add_argument("--offline", action="store_true", help=_OFFLINE_HELP)
    client.add_to(p, "timeout_s", "max_retries", "structured", "max_tokens")


def _generate_arguments(p: argparse.ArgumentParser) -> None:
    _asking(p)
    _propose_flags().add_to(p, "samples", "strict", "name")
    p.add_argument("--out", required=True, help="spec-set YAML to write (attempt log written beside it)")


def _generate_reward_arguments(p: argparse.ArgumentParser) -> None:
    _asking(p)
    p.add_argument("--out", required=True, help="Python file to write (attempt log written beside it)")


def _refine_arguments(rf: argparse.ArgumentParser) -> None:
    client = _client_flags()
    rf.add_argument("--specs", required=True, help="the spec set to revise (YAML or bundled name; a filtered set "
                                                   "carries its filter statistics)")
    rf.add_argument("--filter-report", default=None,
                    help="filter report with the expert robustness: its JSON, or the Markdown report (the JSON "
                         "beside it is read; an old report without one has its table parsed)")
    rf.add_argument("--train-run", default=None, help="training run directory (per-spec robustness in metrics.csv)")
    rf.add_argument("--eval", default=None, dest="eval_dir", help="evaluation folder (metrics.json)")
    client.add_to(rf, "model", "provider", "base_url", "api_key_env")
    _refine_flags().add_to(rf, "temperature", "seed", "max_repairs", "strict", "name")
    rf.add_argument("--cache-dir", default=None, help=_CACHE_HELP)
    rf.add_argument("--offline", action="store_true", help=_OFFLINE_HELP)
    client.add_to(rf, "timeout_s", "max_retries", "structured", "max_tokens")
    rf.add_argument("--out", required=True, help="new spec-set YAML (refine report and attempt log written beside it)")


def _check_arguments(ck: argparse.ArgumentParser) -> None:
    ck.add_argument("file", help="Python file defining compute_dense_reward(ctx)")
    _trial_flags().add_to(ck)


def _aliases(args) -> int:
    from specloco.llm.aliases import alias_table_markdown

    print(alias_table_markdown())
    return 0


def _client(args):
    from specloco.llm.cache import ResponseCache
    from specloco.llm.client import ChatClient

    from specloco.llm.client import ClientConfig

    return ChatClient(ClientConfig(**_client_flags().values(args)), ResponseCache(args.cache_dir), offline=args.offline)


class _status:
    """A rich status line on stderr (silent when stderr is not a terminal)."""

    def __enter__(self):
        err = console(stderr=True)
        self._status = err.status("starting") if err.is_terminal else None
        if self._status is not None:
            self._status.__enter__()
        return self

    def __call__(self, message: str) -> None:
        if self._status is not None:
            self._status.update(message)

    def __exit__(self, *exc):
        if self._status is not None:
            self._status.__exit__(*exc)
        return False


def _prompt(args) -> int:
    from specloco.llm.prompts import reward_prompt, spec_prompt

    p = spec_prompt(args.setting) if args.kind == "specs" else reward_prompt(args.setting)
    if args.json:
        print(json.dumps({"messages": list(p.messages), "schema": p.schema, "sha256": p.sha256}, indent=1,
                         ensure_ascii=False))
    else:
        sys.stdout.write(p.text())
    return 0


def _import(args) -> int:
    from specloco.llm.importers import import_llm_output, write_import

    meta = {}
    if args.model:
        meta["model"] = args.model
    if args.origin:
        meta["origin"] = args.origin
    output_path(args.out, "--out")
    result = import_llm_output(args.file, args.setting, name=args.name, metadata=meta)
    yaml_path, md, _js = write_import(result, args.out)
    c = result.report.counts()
    print(f"{c['mapped'] + c['approximate']} specs imported ({c['approximate']} approximate), "
          f"{c['unmapped']} predicates not mapped, {c['duplicate']} duplicates skipped")
    for p in result.report.unmapped:
        print(f"  not mapped: {p.name} ({p.source}): {p.reason}")
    print(f"report: {md}")
    if yaml_path is None:
        raise ImportFormatError(f"{args.file}: no predicate could be mapped; nothing written to {args.out}")
    print(f"wrote {yaml_path}")
    return 0


def _generate(args) -> int:
    """Ask a model for PSTL specs (structure only), validate every formula against the grammar and the
    signal registry, re-ask with the errors, and write a spec set with provenance."""
    from specloco.llm.propose import ProposeConfig, propose_spec_set, write_proposal

    cfg = ProposeConfig(**{"name": Path(args.out).stem, **_propose_flags().values(args)})
    output_path(args.out, "--out")
    client = _client(args)
    with _status() as status:
        result = propose_spec_set(cfg, client, progress=status)
    out, log = write_proposal(result, args.out)
    cached = sum(a.cached for a in result.attempts)
    print(f"{len(result.spec_set.specs)} specs from {cfg.samples} sample(s), {len(result.attempts)} attempt(s) "
          f"({cached} from cache, {client.network_calls} network call(s))")
    for d in result.dropped:
        print(f"  dropped (still invalid): {d}")
    print(f"wrote {out} and {log}")
    return 0


def _refine(args) -> int:
    """Build the feedback prompt from the spec set and its evidence, ask for a revised structure
    (validated, repaired, cached and logged as by ``generate``; no thresholds taken from the model),
    and write the new set, its refine report (diff with reasons) and the attempt log."""
    from specloco.llm.evidence import gather_evidence
    from specloco.llm.refine import RefineConfig, load_for_refine, refine_spec_set, write_refinement

    old = load_for_refine(args.specs)
    evidence = gather_evidence(old, filter_report=args.filter_report, train_run=args.train_run,
                               eval_dir=args.eval_dir)
    cfg = RefineConfig(**{"name": Path(args.out).stem, **_refine_flags().values(args)})
    output_path(args.out, "--out")
    client = _client(args)
    with _status() as status:
        result = refine_spec_set(old, evidence, cfg, client, progress=status, source=str(args.specs))
    out, report, log = write_refinement(result, args.out)
    c = result.spec_set.metadata["changes"]
    cached = sum(a.cached for a in result.proposal.attempts)
    print(f"{len(result.spec_set.specs)} specs: {c['revised']} revised, {c['added']} added, {c['removed']} removed, "
          f"{c['unchanged']} unchanged; {len(result.proposal.attempts)} attempt(s) ({cached} from cache, "
          f"{client.network_calls} network call(s))")
    for m in evidence.missing:
        print(f"  evidence not available: {m}")
    for d in result.proposal.dropped:
        print(f"  dropped (still invalid): {d}")
    print(f"wrote {out}, {report} and {log}")
    return 0


def _generate_reward(args) -> int:
    """Ask a model for compute_dense_reward(ctx); accept it only after the AST allow-list, a sandboxed
    jit+vmap trial and finite outputs; rejected code goes back with the reason."""
    from specloco.llm.reward_gen import generate_reward_code, write_reward_code

    options = _propose_flags().values(args)
    output_path(args.out, "--out")
    client = _client(args)
    with _status() as status:
        result = generate_reward_code(options.pop("setting"), client, **options, progress=status)
    out, log = write_reward_code(result, args.out)
    print(f"accepted after {len(result.attempts)} attempt(s); terms: {', '.join(result.summary.get('terms', [])) or 'none'}")
    print(f"wrote {out} and {log}")
    return 0


def _reward_check(args) -> int:
    """Check a Text2Reward file as generate-reward checks the model's code: the AST allow-list, then a
    jit+vmap trial in a sandboxed child process (memory, CPU and wall-clock limits), finite outputs."""
    from specloco.rewards.code import RewardCodeError, TrialLimits, check_reward_code

    path = Path(args.file)
    try:
        source = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise RewardCodeError(f"cannot read {path}: {err}") from None
    check = check_reward_code(source, limits=TrialLimits(**_trial_flags().values(args)))
    if not check.accepted:
        raise RewardCodeError(f"{path}: rejected ({check.stage} check): {check.reason}")
    s = check.summary
    print(f"accepted: {path}")
    print(f"  terms: {', '.join(s.get('terms', [])) or 'none'}")
    print(f"  trial reward over {s.get('batch')} sample contexts: min {s.get('reward_min'):.4g}, "
          f"mean {s.get('reward_mean'):.4g}, max {s.get('reward_max'):.4g} (trial {s.get('wall_s', 0):.1f} s)")
    return 0
