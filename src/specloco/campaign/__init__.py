"""The GPU results campaign: a plan of training jobs, a results ledger, one device command per job.

* :mod:`specloco.campaign.plan` — ``results/plan.yaml``: the ordered jobs, their gates, the next job;
* :mod:`specloco.campaign.ledger` — ``results/<setting>/<method>/<seed>/``: whole entries, packed to
  travel back from the device and unpacked here;
* :mod:`specloco.campaign.run` — ``specloco campaign next``: train (``--time-budget``) + evaluate +
  record one job; ``--rehearse`` runs it on the CPU;
* :mod:`specloco.campaign.report` — the README's Results section from the ledger;
* :mod:`specloco.campaign.wheelhouse` — ``make wheelhouse``: the wheels for the offline install.

``scripts/gpu_run.sh`` is the device command (docs/gpu.md, "The results campaign"). Importing this
package loads no JAX.
"""
