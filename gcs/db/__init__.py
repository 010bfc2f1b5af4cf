"""Ground station storage: SQLAlchemy models (:mod:`gcs.db.models`), engine and migrations
(:mod:`gcs.db.engine`), the batched, journaled writer (:mod:`gcs.db.writer`) and the API's
queries (:mod:`gcs.db.queries`)."""
