"""Study mode: a user study of many participants, each working only on their own sessions.

- :mod:`~swarmatlas.studies.vocabulary`: the typed models the API returns.
- :mod:`~swarmatlas.studies.definition`: a checked definition becomes a stored study.
- :mod:`~swarmatlas.studies.order`: fixed order or a balanced Latin square.
- :mod:`~swarmatlas.studies.participants`: links (code + token, only its hash kept), each
  participant's own taxonomy, the researcher's view of participants.
- :mod:`~swarmatlas.studies.progress`: where a participant is, budgets, the moves.
- :mod:`~swarmatlas.studies.service`: :class:`~swarmatlas.studies.service.Studies`, which
  creates a participant's sessions (the one place: see its ISSUE 10 HOOK) and exports.
- :mod:`~swarmatlas.studies.results`, :mod:`~swarmatlas.studies.export`: the analysis.

Who may call what is the API's business (:mod:`swarmatlas.api.access`); this package never
imports the API.
"""
