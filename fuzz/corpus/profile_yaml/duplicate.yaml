format: hyperspring-profile/1
method: baseline
method: none
