; the lab is dark: walking in makes (unsafe-dark lab) true, and there is no other way
(define (problem dark) (:domain lab)
  (:objects lab - room d1 - door)
  (:init (at hall) (connects d1 hall lab) (lit hall))
  (:goal (and (swept lab) (at lab))))
