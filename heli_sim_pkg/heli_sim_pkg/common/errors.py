"""The one validation error of the project's input files: ``<file>: <field>: <reason>``.

:class:`ValidationError` is the base of the errors of a scenario
(:class:`heli_sim_pkg.world.scenario.ScenarioError`), an aircraft profile
(:class:`heli_sim_pkg.aircraft.profile.ProfileError`) and a campaign or training-set spec
(:class:`heli_sim_pkg.campaign.spec.SpecError`): ``except ValidationError`` catches any of them,
and each names the file, the field path and the reason the same way.
"""


class ValidationError(ValueError):
    """An input file (or mapping) is invalid: ``<file>: <field>: <reason>``.

    Attributes
    ----------
    file : str
        The file (or name, or ``<dict>`` source) being loaded.
    field : str
        Field path, e.g. ``disturbances[1].width_s`` ('' for the file as a whole).
    reason : str
        What is wrong.
    """

    def __init__(self, file, field, reason):
        self.file = str(file)
        self.field = str(field) if field else ''
        self.reason = str(reason)
        super().__init__(f'{self.file}: {self.field}: {self.reason}' if self.field
                         else f'{self.file}: {self.reason}')
