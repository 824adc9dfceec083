# bad: the document is a list, not a mapping
- robot
- task
