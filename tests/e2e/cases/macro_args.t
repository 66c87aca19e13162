" A macro with formal arguments: the rate and the file to write.
MACRO macro_args
run_decay 3 rate3.csv
run_decay 0.5 'rate half.csv'
END
