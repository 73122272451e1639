(define (problem p2) (:domain door)
  (:objects a b c - room)
  (:init (at c) (closed))
  (:goal (and (at a) (closed))))
