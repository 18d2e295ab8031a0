"""From records to tables: run discovery, cell statistics, table rendering and figures (``dfx.aggregate``)."""
