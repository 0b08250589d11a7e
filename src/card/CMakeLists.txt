dynalist_module(card dynalist_diag)
