"""Analysis tools over batch results (reports, plots)."""
