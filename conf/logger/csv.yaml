# Plain CSV metrics in <run dir>/csv.
name: csv
