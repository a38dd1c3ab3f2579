"""Monte Carlo campaigns and fair tuning (docs/campaigns.md).

- :mod:`.spec`: campaign specs (validated, expanded into runs before any run);
- :mod:`.runner`: one row per run on Dask or a plain loop, resumable, into Parquet;
- :mod:`.report`: report.md + figures from the table;
- :mod:`.tuning`: Optuna studies with one budget and one search-space rule for every controller;
- :mod:`.batch`: batches (scenarios x controllers as their files say) on the runner, metrics tables;
- :mod:`.recipes`: the tuned gain sets' procedure over config/gain_recipes.yaml (make-gains);
- :mod:`.verdict`: issue 22's verdict tables from campaign tables;
- :mod:`.front`: a tuning study's position-activity front, front points exported as gain files.

Entry points for scripts (the demo)::

    from heli_sim_pkg.campaign import run_campaign, write_report
    table = run_campaign('fair_comparison', 'results/campaign', workers=2)
    write_report('results/campaign')
"""

from .runner import read_table, run_campaign, run_one
from .spec import CampaignSpec, Run, SpecError, list_specs, load_spec, spec_from_dict


def write_report(out_dir, spec=None, figures=True):
    """Write ``out_dir/report.md`` and ``out_dir/figures/`` from ``out_dir/results.parquet``
    (see :func:`heli_sim_pkg.campaign.report.write_report`); returns the report's path."""
    from .report import write_report as _w
    return _w(out_dir, spec=spec, figures=figures)


__all__ = ['run_campaign', 'write_report', 'read_table', 'run_one', 'load_spec', 'spec_from_dict',
           'list_specs', 'CampaignSpec', 'Run', 'SpecError']
