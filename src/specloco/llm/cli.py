"""CLI of the LLM layer: ``specloco llm prompt|import|aliases``, ``specloco generate``,
``specloco generate-reward`` and ``specloco reward check``.

Provider defaults (``--provider``, or guessed from ``--model`` when no ``--base-url`` is given):

* GPT through OpenAI: ``--model gpt-5.5`` (key in ``OPENAI_API_KEY``);
* Qwen through DashScope's OpenAI-compatible endpoint: ``--model qwen3.6-plus`` (``DASHSCOPE_API_KEY``);
* Qwen on your own vLLM server: ``--provider vllm --model Qwen/Qwen3-8B`` (``http://localhost:8000/v1``);
* Qwen on Ollama: ``--provider ollama --model qwen3:8b`` (``http://localhost:11434/v1``, no key);
* anything else OpenAI-compatible: ``--base-url URL --api-key-env VAR``.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from specloco.llm.client import PROVIDERS, STRUCTURED_MODES
from specloco.vocab import SETTINGS


_PROVIDER_HELP = """\
providers (--provider, or guessed from --model when --base-url is not given):
  openai      https://api.openai.com/v1                               key: OPENAI_API_KEY     (gpt-5.5, ...)
  dashscope   https://dashscope-intl.aliyuncs.com/compatible-mode/v1  key: DASHSCOPE_API_KEY  (qwen3.6-plus, ...)
  vllm        http://localhost:8000/v1                                key: VLLM_API_KEY (optional)
  ollama      http://localhost:11434/v1                               no key (qwen3:8b, ...)
  openrouter  https://openrouter.ai/api/v1                            key: OPENROUTER_API_KEY (vendor/model)
A model name starting with "qwen" defaults to dashscope, one with a "/" to openrouter, others to openai.
Answers are cached by (model, messages, sampling, schema); --offline replays the cache only.
examples:
  specloco generate --setting mg --model gpt-5.5 --out specs/gpt-mg.yaml
  specloco generate --setting ga --model qwen3.6-plus --samples 3 --temperature 0.7 --seed 0 --out qwen-ga.yaml
  specloco generate --setting mg --provider ollama --model qwen3:8b --out local-mg.yaml
"""


def _add_client_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--setting", required=True, choices=SETTINGS, help="ga: gait-agnostic, mg: gait-aware")
    p.add_argument("--model", required=True, help="model name as the server knows it (gpt-5.5, qwen3.6-plus, ...)")
    p.add_argument("--provider", choices=sorted(PROVIDERS), default=None,
                   help="connection defaults (default: guessed from the model name)")
    p.add_argument("--base-url", default=None, help="OpenAI-compatible /v1 URL (overrides the provider's)")
    p.add_argument("--api-key-env", default=None, help="environment variable holding the API key")
    p.add_argument("--temperature", type=float, default=None, help="sampling temperature (server default if unset)")
    p.add_argument("--seed", type=int, default=None, help="sampling seed (sample i uses seed + i)")
    p.add_argument("--max-repairs", type=int, default=2, help="re-asks after an invalid answer (default 2)")
    p.add_argument("--cache-dir", default=None, help="response cache folder (default ~/.cache/specloco/llm)")
    p.add_argument("--offline", action="store_true", help="use only cached answers; fail on a cache miss")
    p.add_argument("--timeout", type=float, default=180.0, help="seconds to wait for one answer (default 180)")
    p.add_argument("--retries", type=int, default=4, help="retries on 429/5xx/timeouts (default 4)")
    p.add_argument("--structured", choices=STRUCTURED_MODES, default="auto",
                   help="structured-output mode (default auto: JSON schema, falling back to plain JSON)")
    p.add_argument("--max-tokens", type=int, default=None, help="completion token cap sent to the server")


def register(subparsers) -> None:
    llm = subparsers.add_parser("llm", help="LLM prompts, recorded-output import, alias table")
    sub = llm.add_subparsers(dest="llm_command", metavar="COMMAND")

    pr = sub.add_parser("prompt", help="print the prompt built from the grammar and the signal registry")
    pr.add_argument("--setting", required=True, choices=SETTINGS)
    pr.add_argument("--kind", choices=("specs", "reward"), default="specs", help="spec proposal or Text2Reward")
    pr.add_argument("--json", action="store_true", help="print messages and schema as JSON")
    pr.set_defaults(func=_prompt)

    im = sub.add_parser("import", help="import a recorded LLM output (the paper's JSON format) as a spec set")
    im.add_argument("file", help="JSON file (code fences and prose around the JSON are tolerated)")
    im.add_argument("--setting", required=True, choices=SETTINGS)
    im.add_argument("--out", required=True, help="spec-set YAML to write (report written beside it)")
    im.add_argument("--name", default=None, help="spec-set name (default: from the file name)")
    im.add_argument("--model", default=None, help="model that wrote the file (recorded as provenance)")
    im.add_argument("--origin", default=None, help="where the file comes from (recorded as provenance)")
    im.set_defaults(func=_import)

    al = sub.add_parser("aliases", help="print the alias table (LLM names -> registry signals) as Markdown")
    al.set_defaults(func=lambda args: (print(__import__("specloco.llm.aliases", fromlist=["x"]).alias_table_markdown()), 0)[1])
    llm.set_defaults(func=lambda args: (llm.print_help(), 2)[1])

    gen = subparsers.add_parser(
        "generate", help="ask an LLM for a spec set (validated, repaired, cached)",
        description="Ask a model for PSTL specs (structure only), validate every formula against the grammar "
        "and the signal registry, re-ask with the errors, and write a spec set with provenance.",
        epilog=_PROVIDER_HELP, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _add_client_args(gen)
    gen.add_argument("--samples", type=int, default=1, help="independent answers to merge (default 1)")
    gen.add_argument("--strict", action="store_true", help="fail if any spec is still invalid after the repairs")
    gen.add_argument("--name", default=None, help="spec-set name")
    gen.add_argument("--out", required=True, help="spec-set YAML to write (attempt log written beside it)")
    gen.set_defaults(func=_generate)

    gr = subparsers.add_parser(
        "generate-reward", help="Text2Reward: ask an LLM for reward code, check it, repair",
        description="Ask a model for compute_dense_reward(ctx); accept it only after the AST allow-list, a "
        "sandboxed jit+vmap trial and finite outputs; rejected code goes back with the reason.",
        epilog=_PROVIDER_HELP, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    _add_client_args(gr)
    gr.add_argument("--out", required=True, help="Python file to write (attempt log written beside it)")
    gr.set_defaults(func=_generate_reward)

    if "reward" in getattr(subparsers, "choices", {}):
        rw = subparsers.choices["reward"]
        rsub = next(a for a in rw._actions if isinstance(a, argparse._SubParsersAction))  # noqa: SLF001
    else:
        rw = subparsers.add_parser("reward", help="reward utilities")
        rsub = rw.add_subparsers(dest="reward_command", metavar="COMMAND")
        rw.set_defaults(func=lambda args: (rw.print_help(), 2)[1])
    ck = rsub.add_parser("check", help="run the Text2Reward code checks (AST allow-list, sandboxed trial)")
    ck.add_argument("file", help="Python file defining compute_dense_reward(ctx)")
    ck.add_argument("--memory-mib", type=int, default=3072, help="trial memory limit (default 3072)")
    ck.add_argument("--timeout", type=float, default=90.0, help="trial wall-clock limit in s (default 90)")
    ck.add_argument("--cpu-s", type=int, default=60, help="trial CPU-time limit in s (default 60)")
    ck.set_defaults(func=_reward_check)


def _client(args):
    from specloco.llm.cache import ResponseCache
    from specloco.llm.client import ChatClient, ClientConfig

    cfg = ClientConfig(
        model=args.model, provider=args.provider, base_url=args.base_url, api_key_env=args.api_key_env,
        timeout_s=args.timeout, max_retries=args.retries, structured=args.structured, max_tokens=args.max_tokens,
    )
    return ChatClient(cfg, ResponseCache(args.cache_dir), offline=args.offline)


class _status:
    """A rich status line on stderr (silent when stderr is not a terminal)."""

    def __enter__(self):
        from rich.console import Console

        console = Console(stderr=True)
        self._status = console.status("starting") if console.is_terminal else None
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
    from specloco.llm.errors import ImportFormatError
    from specloco.llm.importers import import_llm_output, write_import

    meta = {}
    if args.model:
        meta["model"] = args.model
    if args.origin:
        meta["origin"] = args.origin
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
    from specloco.llm.propose import ProposeConfig, propose_spec_set, write_proposal

    cfg = ProposeConfig(
        setting=args.setting, samples=args.samples, temperature=args.temperature, seed=args.seed,
        max_repairs=args.max_repairs, strict=args.strict, name=args.name or Path(args.out).stem,
    )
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


def _generate_reward(args) -> int:
    from specloco.llm.reward_gen import generate_reward_code, write_reward_code

    client = _client(args)
    with _status() as status:
        result = generate_reward_code(
            args.setting, client, max_repairs=args.max_repairs, temperature=args.temperature, seed=args.seed,
            progress=status,
        )
    out, log = write_reward_code(result, args.out)
    print(f"accepted after {len(result.attempts)} attempt(s); terms: {', '.join(result.summary.get('terms', [])) or 'none'}")
    print(f"wrote {out} and {log}")
    return 0


def _reward_check(args) -> int:
    from specloco.rewards.code import RewardCodeError, TrialLimits, check_reward_code

    path = Path(args.file)
    try:
        source = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise RewardCodeError(f"cannot read {path}: {err}") from None
    limits = TrialLimits(memory_mib=args.memory_mib, cpu_s=args.cpu_s, wall_s=args.timeout)
    check = check_reward_code(source, limits=limits)
    if not check.accepted:
        raise RewardCodeError(f"{path}: rejected ({check.stage} check): {check.reason}")
    s = check.summary
    print(f"accepted: {path}")
    print(f"  terms: {', '.join(s.get('terms', [])) or 'none'}")
    print(f"  trial reward over {s.get('batch')} sample contexts: min {s.get('reward_min'):.4g}, "
          f"mean {s.get('reward_mean'):.4g}, max {s.get('reward_max'):.4g} (trial {s.get('wall_s', 0):.1f} s)")
    return 0
