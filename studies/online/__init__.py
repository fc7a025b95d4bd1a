"""The same study online (issue 23): the session plan a web page runs, the data server
that writes the lab's BIDS session files from posted trials, and the identity mapping of
platform ids (Prolific, a generic ``?id=``) to pseudonymous participant ids.

- :mod:`studies.online.plan`: ``affectlab-online-plan/1``, one participant's session as
  JSON, from the same ``study.yaml``, trials and design as a lab session;
- :mod:`studies.online.rows`: a posted row checked against its planned trial, and the
  full row the lab writes;
- :mod:`studies.online.participants`: platform id -> participant id through the study's
  identity store;
- :mod:`studies.online.server`: ``affectlab online serve`` (Starlette and uvicorn).
"""
