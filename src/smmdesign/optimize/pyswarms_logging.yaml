# pyswarms reads this through LOG_CFG while smmdesign builds its objects: change nothing
# (incremental), so that pyswarms neither adds handlers nor writes report.log.
version: 1
incremental: true
