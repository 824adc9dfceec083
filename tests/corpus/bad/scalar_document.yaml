# bad: the document is a single word
kleg
