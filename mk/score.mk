# score.mk - the landed goldens scored against the paper's claims (`clayfilm score`;
# docs/reproduction.md, "How the score is computed"): the slip table from the 640-run sweep
# golden, the t_d = 1 cross-over from its sweep golden, the crack counts from the L = 80 golden
# films' expected summaries (the paper scheme's, checked by make golden-check-all). Prints the
# score and the verdict; exit 0 whatever the verdict (2 if a golden cannot be read).
.PHONY: score
SCORE_GOLDEN = golden/sweeps
score: $(B)/clayfilm
	$(B)/clayfilm score \
	  --table $(SCORE_GOLDEN)/slip_table_full.results.csv --spec $(SCORE_GOLDEN)/slip_table_full.spec \
	  --crossover $(SCORE_GOLDEN)/s2_crossover_td1.results.csv --spec $(SCORE_GOLDEN)/s2_crossover_td1.spec \
	  $(foreach h,4 8 12,--counts golden/paper_L80_H$(h).expected --spec golden/paper_L80_H$(h).scene)
